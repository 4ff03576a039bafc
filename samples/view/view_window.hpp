// texgraph-view's window: GLFW with a Vulkan swapchain, the same renderer as headless (the pass graph, in
// the form asked for). Drag with the left button to orbit, with the right or middle one to pan, scroll to
// zoom; D and Shift+D step through the debug views, S switches between pbr and classic shading, C steps
// through the file's cameras and back to the orbit, R resets the camera, Space plays and pauses the
// animations (looping), V steps through the material variants (KHR_materials_variants) and back to the
// file's materials, T steps through the tone curves, = and - change the exposure by half a stop, Tab shows
// and hides the panel (view_panel.hpp), F12 writes a screenshot of what is shown, Escape or Q closes. A
// .gltf or .glb dropped on the window replaces the scene, an image file or a folder of cube faces the
// environment; one that cannot be read leaves both as they were, its error in the panel.
#pragma once

#include "program.hpp"
#include "progress_line.hpp"
#include "texgraph/gpu/engine.hpp"
#include "texgraph/gpu/scene_technique_renderer.hpp"
#include "texgraph/image_lighting.hpp"

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace texview {

// GLFW, initialized for Vulkan windows; terminated when destroyed. Throws texgraph::Error when there is no
// display or no Vulkan loader.
class WindowSystem {
public:
    WindowSystem();
    ~WindowSystem();
    WindowSystem(const WindowSystem&) = delete;
    WindowSystem& operator=(const WindowSystem&) = delete;
    // What the Vulkan instance needs for this system's surfaces.
    std::vector<std::string> instanceExtensions() const;
};

struct WindowOptions {
    std::uint32_t width = 1024, height = 768;
    std::string title;
    std::array<float, 3> orbit{0.0f, 0.0f, 0.0f}; // yaw, pitch, distance (0: framed)
    std::filesystem::path screenshot; // where F12 writes; empty: next to the scene, <name>-screenshot.png
    ProgressLine* progress = nullptr; // hears of the upload, and is finished before the first frame
    texgraph::SceneForm form;         // what every frame is drawn in
    texgraph::MaterialTechniqueOptions lowering;
    int animation = texgraph::kAllAnimations; // what Space plays
    float time = 0.0f;                        // where it starts
    bool panel = true;                        // the on-screen panel (view_panel.hpp), Tab hides it
    std::string environmentName;              // what the panel says lights the scene
    // --background was given: a dropped environment keeps it (otherwise it is shown behind the scene, as
    // a map given with --env is).
    bool backgroundChosen = false;
    // How an environment dropped on the window is made (as --env-size and the engine's cache make one).
    int environmentSize = 128;
    std::uint32_t samples = 1; // per pixel of the picture (--msaa)
    std::optional<std::filesystem::path> cacheDirectory;
};

// Opens the window and draws the scene until it is closed.
// The scene is posed as its animations play.
void runWindow(const WindowSystem& system, texgraph::Engine& engine, texgraph::ViewScene& scene,
               const texgraph::PrefilteredEnvironment& environment, texgraph::ViewSettings settings,
               const WindowOptions& options);

} // namespace texview
