// The window's on-screen panel: Dear ImGui (Debian's libimgui-dev) through its GLFW and Vulkan backends,
// drawn into the picture after the scene, so that a screenshot holds what the user sees. It shows the
// scene (its node tree with each primitive's material, and what --explain says), the look's controls (debug
// view, shading, tone curve, exposure, camera, variant, animation), the last frame's time and the keys.
#pragma once

#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/view_scene.hpp"

#include <string>
#include <vulkan/vulkan_raii.hpp>

struct GLFWwindow;

namespace texview {

// What the panel's controls edit: the window's controls (view_window.cpp) point these at their own fields.
struct PanelControls {
    int* debug;      // index into texgraph::kViewDebugViews
    bool* classic;   // classic shading instead of pbr
    int* toneMapper; // index into texgraph::toneMappers()
    float* exposureStops;
    float* environmentYaw;   // degrees, added to the command line's
    float* environmentStops; // the environment's intensity, in stops
    int* camera;             // -1: the orbit camera
    int* variant;            // -1: the file's materials
    bool* playing;
    const bool* animated; // whether the scene has animations to play
};

// What the panel reports besides its controls.
struct PanelStatus {
    double frameMilliseconds = 0.0; // the last frame, recorded to presented
    std::string environment;        // what lights the scene
    std::string message;            // the latest error or notice (a bad file dropped), shown until replaced
};

class ViewPanel {
public:
    // Installs ImGui's GLFW callbacks, which call the window's own first. `picture` is a target like the
    // ones the panel is drawn into (its format).
    ViewPanel(GLFWwindow* window, const texgraph::Context& context, const texgraph::RenderTarget& picture);
    ~ViewPanel();
    ViewPanel(const ViewPanel&) = delete;
    ViewPanel& operator=(const ViewPanel&) = delete;

    // The scene the panel describes (its --explain text is made here, once per scene).
    void describe(const texgraph::ViewScene& scene);
    // Whether the pointer at (x, y) (window coordinates) is the panel's: over where it was last drawn, or
    // holding one of its controls (the window then neither orbits nor zooms). Decided by place, not by
    // ImGui's last frame, since several events can come before the next frame.
    bool ownsPointer(double x, double y) const;
    // Lays out this frame's panel; returns whether a control changed.
    bool build(const PanelControls& controls, const PanelStatus& status);
    // Draws what build() laid out over `picture` (its rendering ended).
    void record(const vk::raii::CommandBuffer& cmd, const texgraph::RenderTarget& picture);

private:
    const texgraph::Context* context_;
    vk::raii::DescriptorPool pool_{nullptr};
    vk::raii::RenderPass renderPass_{nullptr};
    vk::raii::Framebuffer framebuffer_{nullptr};
    vk::ImageView framebufferView_{};                   // the picture view framebuffer_ was made for
    float left_ = 0, top_ = 0, right_ = 0, bottom_ = 0; // where the panel was last laid out
    // The scene's node tree, with each node's primitives and what their materials are.
    struct TreeNode {
        std::string label;
        std::vector<int> children;
        std::vector<std::string> primitives;
    };
    std::vector<TreeNode> tree_;
    std::vector<int> roots_;
    std::vector<std::string> unplaced_; // primitives of a document without nodes
    void buildTree(int node) const;
    std::string title_, explained_;
    std::vector<std::string> cameras_, variants_;
    std::vector<std::string> views_, curves_; // the debug views' and tone curves' names, from their tables
};

} // namespace texview
