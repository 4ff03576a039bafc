// texgraph-view: renders a glTF 2.0 scene (.gltf or .glb) through the pass graph, every material lowered to
// a technique: its metallic-roughness BRDF lit by an environment map, or the lecture's classic techniques on
// the same material, or a debug view of one input, in the multi-texture or multi-pass form, to an image or
// in a window; --explain prints each material's technique and plan and why, and which images were decoded;
// --report what each step of getting the first image took. A load that takes longer than a second shows
// its progress.
#include "load_report.hpp"
#include "opaque_picture.hpp"
#include "options.hpp"
#include "program.hpp"
#include "progress_line.hpp"
#include "technique_form.hpp"
#include "texgraph/environment_cache.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/image_io.hpp"
#include "view_window.hpp"

#include <algorithm>
#include <iostream>

int main(int argc, char** argv) {
    texview::LoadReport report; // from here: what runs before main is the loader's, not the viewer's
    CLI::App app("Render a glTF scene with texgraph", "texgraph-view");
    texview::Options o;
    texgraph::program::EngineFlags engineFlags;
    texview::addOptions(app, o);
    texgraph::program::addEngineFlags(app, engineFlags);

    return texgraph::program::run(app, argc, argv, [&] {
        const auto [width, height] = texgraph::program::parseSize(o.size);
        const auto orbit = o.orbit.empty() ? std::array<float, 3>{0, 0, 0} : *texview::parseOrbit(o.orbit);
        texview::ProgressLine progress(std::filesystem::path(o.scenePath).filename().string(),
                                       std::chrono::duration<double>(o.progressAfter));
        // Everything from files first: a bad scene or environment fails before the device is touched and
        // leaves nothing written.
        texgraph::ViewScene scene = texgraph::loadViewScene(
            o.scenePath, progress.callback(), {.materialVariant = o.variant, .everyVariant = o.window});
        report.step("load");
        for (const auto& warning : scene.warnings)
            std::cerr << "texgraph-view: warning: " << warning << "\n";
        const int animation = texview::animationOf(o.animation, scene);
        if (o.time >= 0.0f) texgraph::poseViewScene(scene, o.time, animation);
        if (o.cameraIndex >= static_cast<int>(scene.cameras.size()))
            throw texgraph::Error(o.scenePath + ": has " + std::to_string(scene.cameras.size()) +
                                  " cameras; --camera " + std::to_string(o.cameraIndex) + " does not exist");
        progress.update({.step = "prefiltering the environment"});
        const texgraph::TextureSource environmentSource = texview::environmentSource(o.env, o.envSize);
        const auto environment =
            texgraph::prefilterEnvironmentCached(texview::loadEnvironment(environmentSource), o.envSize,
                                                 texgraph::program::cacheDirectory(engineFlags));
        report.step("environment");
        const texgraph::ViewSettings settings = texview::settingsOf(o);
        if (o.explain)
            std::cout << explainViewAnalysis(scene, analyseViewScene(scene, settings.look.shading));
        const texgraph::SceneForm form = texview::sceneFormOf(o);
        const texgraph::MaterialTechniqueOptions lowering = texview::loweringOf(o, scene, environmentSource);

        if (o.window) {
            const texview::WindowSystem windows; // before the device: the instance needs its extensions
            engineFlags.instanceExtensions = windows.instanceExtensions();
            engineFlags.presentation = true;
            progress.update({.step = "opening the device"});
            auto engine = texgraph::program::createEngine(engineFlags);
            texview::runWindow(windows, *engine, scene, environment, settings,
                               {.width = width,
                                .height = height,
                                .title = "texgraph-view - " + scene.path.filename().string(),
                                .orbit = orbit,
                                .screenshot = o.screenshot,
                                .progress = &progress,
                                .form = form,
                                .lowering = lowering,
                                .animation = animation,
                                .time = std::max(0.0f, o.time),
                                .panel = o.panel == "on",
                                .environmentName = o.env,
                                .backgroundChosen = !o.background.empty(),
                                .environmentSize = o.envSize,
                                .samples = static_cast<std::uint32_t>(o.msaa),
                                .cacheDirectory = texgraph::program::cacheDirectory(engineFlags)});
            return;
        }

        const std::filesystem::path output = o.out.empty()
                                                 ? std::filesystem::path(scene.path.stem().string() + ".png")
                                                 : std::filesystem::path(o.out);
        progress.update({.step = "opening the device"});
        auto engine = texgraph::program::createEngine(engineFlags);
        report.step("device");
        // Every material's technique through the pass graph.
        texgraph::SceneTechniqueRenderer techniques(engine->context(), engine->shaders(), engine->samplers(),
                                                    scene, environment, &engine->pipelineCache(),
                                                    progress.callback(), lowering);
        report.step("upload");
        const float aspect = static_cast<float>(width) / static_cast<float>(height);
        const auto frame =
            o.cameraIndex >= 0
                ? texgraph::cameraFrame(scene.cameras[static_cast<std::size_t>(o.cameraIndex)], aspect)
                : texgraph::orbitFrame(scene, aspect, orbit[0], orbit[1], orbit[2]);
        const texgraph::RenderTarget target(
            engine->context(), {.width = width,
                                .height = height,
                                .format = output.extension() == ".exr" ? texgraph::TargetFormat::Rgba32F
                                                                       : texgraph::TargetFormat::Rgba8Srgb,
                                .samples = static_cast<std::uint32_t>(o.msaa)});
        progress.update({.step = "compiling shaders"});
        const auto& plans = techniques.prepare(target, form, settings);
        report.step("compile");
        if (o.explain)
            std::cout << texview::explainTechniques(scene, techniques, plans) << report.stepsLine()
                      << texview::deviceMemoryLine(engine->context().memoryTally());
        progress.finish();
        const auto render = [&] { techniques.render(target, frame, settings, form); };
        render();
        report.step("first frame");
        texgraph::Image picture = texgraph::readback(engine->context(), target);
        texview::makeOpaque(picture);
        texgraph::writeImage(output, picture);
        report.step("write");
        std::cout << "texgraph-view: wrote " << output.string() << " (" << techniques.stats().techniques
                  << " techniques, " << techniques.stats().renderer.variants << " shader variants, "
                  << techniques.stats().texturesUploaded << " textures with "
                  << techniques.stats().levelsUploaded << " levels, ";
        std::cout << scene.decodedImages << " of " << scene.images.size() << " images decoded)\n";
        if (o.report) {
            report.steadyFrame(render);
            std::cout << report.text(scene.path.filename().string());
        }
    });
}
