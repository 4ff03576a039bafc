// The interactive loop: GLFW events become orbit, pan and zoom, debug-view and shading changes; a frame is
// rendered through the pass graph into a RenderTarget of the window's size and presented through the
// Swapchain only when something changed (the loop sleeps on events in between).
#include "view_window.hpp"

#include "dropped_load.hpp"
#include "opaque_picture.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/swapchain.hpp"
#include "texgraph/image_io.hpp"
#include "view_panel.hpp"
#include "window_controls.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <chrono>
#include <cmath>
#include <deque>
#include <iostream>
#include <utility>

namespace texview {
namespace {

vk::Extent2D framebufferSize(GLFWwindow* window) {
    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    return {static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height)};
}

} // namespace

WindowSystem::WindowSystem() {
    if (!glfwInit())
        throw texgraph::Error("texgraph-view --window: cannot open the display (is DISPLAY set?)");
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        throw texgraph::Error("texgraph-view --window: GLFW finds no Vulkan loader");
    }
}

WindowSystem::~WindowSystem() {
    glfwTerminate();
}

std::vector<std::string> WindowSystem::instanceExtensions() const {
    std::uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    return {names, names + count};
}

void runWindow(const WindowSystem&, texgraph::Engine& engine, texgraph::ViewScene& scene,
               const texgraph::PrefilteredEnvironment& environment, texgraph::ViewSettings settings,
               const WindowOptions& options) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    std::unique_ptr<GLFWwindow, void (*)(GLFWwindow*)> window(
        glfwCreateWindow(static_cast<int>(options.width), static_cast<int>(options.height),
                         options.title.c_str(), nullptr, nullptr),
        glfwDestroyWindow);
    if (!window) throw texgraph::Error("texgraph-view --window: cannot create a window");
    Controls controls{.yaw = options.orbit[0],
                      .pitch = options.orbit[1],
                      .distance = options.orbit[2],
                      .initial = options.orbit};
    // The first look is the one asked for on the command line.
    for (std::size_t v = 0; v < std::size(texgraph::kViewDebugViews); ++v)
        if (texgraph::kViewDebugViews[v] == settings.look.debug) controls.debug = static_cast<int>(v);
    controls.classic = settings.look.shading == texgraph::ViewShading::Classic;
    for (std::size_t t = 0; t < texgraph::toneMappers().size(); ++t)
        if (texgraph::toneMappers()[t].mapper == settings.toneMapper)
            controls.toneMapper = static_cast<int>(t);
    const float exposure = settings.exposure, environmentYaw = settings.environmentYawDegrees,
                environmentIntensity = settings.environmentIntensity;
    installControls(window.get(), controls);

    const auto& context = engine.context();
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    if (glfwCreateWindowSurface(*context.instance(), window.get(), nullptr, &surface) != VK_SUCCESS)
        throw texgraph::Error("texgraph-view --window: cannot make a Vulkan surface for the window");
    texgraph::Swapchain swapchain(context, surface, framebufferSize(window.get()));
    // What lights the scene: the command line's environment until one is dropped on the window.
    const texgraph::PrefilteredEnvironment* lighting = &environment;
    std::unique_ptr<texgraph::PrefilteredEnvironment> droppedEnvironment;
    texgraph::MaterialTechniqueOptions lowering = options.lowering;
    // Made anew for another material variant (its materials are other techniques, with other images), a
    // dropped scene or a dropped environment.
    const auto makeRenderer = [&] {
        // new from the factory's prvalue: the renderer is made in place (it cannot be moved).
        return std::unique_ptr<texgraph::SceneTechniqueRenderer>(
            new texgraph::SceneTechniqueRenderer(engine.sceneTechniqueRenderer(
                scene, *lighting,
                options.progress ? options.progress->callback() : texgraph::LoadProgressCallback{},
                lowering)));
    };
    auto renderer = makeRenderer();
    auto makeTarget = [&] {
        return std::make_unique<texgraph::RenderTarget>(
            context, texgraph::RenderTargetDesc{.width = swapchain.extent().width,
                                                .height = swapchain.extent().height,
                                                .samples = options.samples});
    };
    auto target = makeTarget();
    const std::filesystem::path screenshotFile =
        options.screenshot.empty() ? std::filesystem::path(scene.path.stem().string() + "-screenshot.png")
                                   : options.screenshot;
    std::unique_ptr<ViewPanel> panel;
    if (options.panel) {
        panel = std::make_unique<ViewPanel>(window.get(), context, *target);
        controls.panelShown = panel.get();
    }
    controls.panel = options.panel;
    const PanelControls panelControls{.debug = &controls.debug,
                                      .classic = &controls.classic,
                                      .toneMapper = &controls.toneMapper,
                                      .exposureStops = &controls.exposureStops,
                                      .environmentYaw = &controls.environmentYaw,
                                      .environmentStops = &controls.environmentStops,
                                      .camera = &controls.camera,
                                      .variant = &controls.variant,
                                      .playing = &controls.playing,
                                      .animated = &controls.animated};
    PanelStatus status{.environment = options.environmentName};
    int settle = 0; // frames still to draw after an event: the panel shows what a click did a frame later
    if (options.progress) options.progress->finish();
    // Playing: the time runs with the clock from where it was paused, looping over the longest animation.
    // The orbit keeps the framing of the pose the window opened with, so that the camera stays still.
    glm::vec3 framedMin{0.0f}, framedMax{0.0f};
    double loop = 1.0, time = options.time, playedFrom = 0.0;
    bool wasPlaying = false;
    // What the window shows of the scene: its cameras, variants and animations, its framing and its name.
    const auto adoptScene = [&] {
        controls.cameras = static_cast<int>(scene.cameras.size());
        controls.camera = -1;
        controls.animated = !scene.animations.empty() && options.animation != texgraph::kNoAnimation;
        controls.playing = false;
        controls.variants = static_cast<int>(scene.materialVariants.size());
        controls.variant = scene.materialVariant;
        framedMin = scene.boundsMin, framedMax = scene.boundsMax;
        loop = std::max(1e-3, static_cast<double>(scene.animationEnd()));
        if (panel) panel->describe(scene);
        glfwSetWindowTitle(window.get(), ("texgraph-view - " + scene.path.filename().string()).c_str());
    };
    adoptScene();
    // A dropped file replaces the scene or the environment once it has been read whole, on a thread of its
    // own; until then, and when it cannot be read, what is shown stays and the window keeps answering.
    std::unique_ptr<DroppedLoad> loading;
    std::deque<std::string> queued;
    const auto adoptDropped = [&] {
        const std::filesystem::path path = loading->path();
        try {
            DroppedLoad::Result result = loading->take();
            context.device().waitIdle();
            renderer.reset(); // it points into the scene and the environment
            if (result.scene) {
                scene = std::move(*result.scene);
                adoptScene();
                time = 0.0;
            } else {
                droppedEnvironment = std::move(result.environment);
                lighting = droppedEnvironment.get();
                lowering.reflection = *result.environmentSource;
                if (!options.backgroundChosen)
                    lowering.background = texgraph::MaterialTechniqueOptions::Background::Environment;
                status.environment = path.string();
            }
            renderer = makeRenderer();
            status.message = "opened " + path.filename().string();
            std::cout << "texgraph-view: opened " << path.string() << std::endl;
        } catch (const texgraph::Error& e) {
            if (!renderer) renderer = makeRenderer(); // the scene and environment it was made with
            status.message = e.what();
            std::cerr << "texgraph-view: " << e.what() << std::endl;
        }
        loading.reset();
    };
    while (!glfwWindowShouldClose(window.get())) {
        // Quiet when idle: with nothing new to show, sleep until the next event instead of drawing again.
        if (controls.changed || controls.playing || settle > 0)
            glfwPollEvents();
        else if (loading)
            glfwWaitEventsTimeout(0.25); // the panel's progress line moves on
        else
            glfwWaitEvents();
        for (std::string& path : std::exchange(controls.dropped, {}))
            queued.push_back(std::move(path));
        if (!loading && !queued.empty()) {
            loading = std::make_unique<DroppedLoad>(queued.front(), options.environmentSize,
                                                    options.cacheDirectory, [] { glfwPostEmptyEvent(); });
            queued.pop_front();
            status.message.clear();
        }
        if (loading && loading->ready()) {
            adoptDropped();
            controls.changed = true;
        } else if (loading && panel) {
            std::string progress = loading->progress();
            if (progress != status.message) status.message = std::move(progress), controls.changed = true;
        }
        if (controls.playing) {
            if (!wasPlaying) playedFrom = glfwGetTime() - time;
            time = std::fmod(glfwGetTime() - playedFrom, loop);
            texgraph::poseViewScene(scene, time, options.animation);
            scene.boundsMin = framedMin, scene.boundsMax = framedMax;
            renderer->updatePose();
            controls.changed = true;
        }
        wasPlaying = controls.playing;
        if (!controls.changed && settle == 0) continue;
        settle = controls.changed && panel ? 2 : std::max(0, settle - 1);
        controls.changed = false;
        const bool panelShown = panel && controls.panel;
        if (panelShown) panel->build(panelControls, status); // its controls apply to this frame
        if (controls.variant != scene.materialVariant) {
            texgraph::selectMaterialVariant(scene, controls.variant);
            renderer = makeRenderer();
            std::cout << "texgraph-view: material variant "
                      << (controls.variant < 0
                              ? std::string("none (the file's materials)")
                              : std::to_string(controls.variant) + " \"" +
                                    scene.materialVariants[static_cast<std::size_t>(controls.variant)] + "\"")
                      << std::endl;
        }
        if (controls.resized) {
            controls.resized = false;
            swapchain.recreate(framebufferSize(window.get()));
            target = makeTarget();
        }
        const float aspect =
            static_cast<float>(swapchain.extent().width) / static_cast<float>(swapchain.extent().height);
        const auto framed =
            texgraph::orbitFrame(scene, aspect, controls.yaw, controls.pitch, 0.0f, controls.pan);
        controls.framedDistance =
            glm::length(framed.eye - (0.5f * (scene.boundsMin + scene.boundsMax) + controls.pan));
        const auto frame =
            controls.camera >= 0
                ? texgraph::cameraFrame(scene.cameras[static_cast<std::size_t>(controls.camera)], aspect)
                : texgraph::orbitFrame(scene, aspect, controls.yaw, controls.pitch, controls.distance,
                                       controls.pan);
        controls.right = glm::vec3(glm::transpose(frame.view)[0]),
        controls.up = glm::vec3(glm::transpose(frame.view)[1]);
        settings.toneMapper = texgraph::toneMappers()[static_cast<std::size_t>(controls.toneMapper)].mapper;
        settings.exposure = exposure * std::exp2(controls.exposureStops);
        settings.environmentYawDegrees = environmentYaw + controls.environmentYaw;
        settings.environmentIntensity = environmentIntensity * std::exp2(controls.environmentStops);
        settings.look = texgraph::toneMappedLook(
            {.shading = controls.classic ? texgraph::ViewShading::Classic : texgraph::ViewShading::Pbr,
             .debug = texgraph::kViewDebugViews[controls.debug]},
            settings.toneMapper, options.form.intermediate);
        renderer->prepare(*target, options.form, settings); // a new look or value is ready before recording
        texgraph::Image shot;
        const bool wantShot = controls.screenshot;
        const auto started = std::chrono::steady_clock::now();
        const bool shown = swapchain.present(
            *target,
            [&](const vk::raii::CommandBuffer& cmd) {
                renderer->record(cmd, *target, frame, settings, options.form);
                if (panelShown) panel->record(cmd, *target);
            },
            wantShot ? &shot : nullptr);
        status.frameMilliseconds =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
        if (!shown) {
            controls.resized = controls.changed = true; // out of date: make the images anew, draw again
            continue;
        }
        if (wantShot) {
            controls.screenshot = false;
            makeOpaque(shot);
            texgraph::writeImage(screenshotFile, shot);
            std::cout << "texgraph-view: wrote " << screenshotFile.string() << " (" << shot.width << "x"
                      << shot.height << ")" << std::endl;
        }
    }
}

} // namespace texview
