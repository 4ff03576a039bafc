// Presenting rendered frames in a window. The engine renders into its own RenderTarget as it does headless;
// a Swapchain copies that target's colour into the window's next image and presents it, so a windowed frame
// is the same image a headless run writes. The window and its surface come from the windowing library
// (the viewer uses GLFW); the Context must be made with its instance extensions and `presentation` on.
#pragma once

#include "texgraph/gpu/gpu_memory.hpp"
#include "texgraph/image.hpp"

#include <functional>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

namespace texgraph {

class Context;
class RenderTarget;

class Swapchain {
public:
    // Takes ownership of `surface`, made from context.instance(). Throws texgraph::Error when the device's
    // queue cannot present to it or it offers no usable format.
    Swapchain(const Context& context, vk::SurfaceKHR surface, vk::Extent2D framebufferSize);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // The size of the window's images; what the frame's RenderTarget should be.
    vk::Extent2D extent() const { return extent_; }
    vk::Format format() const { return format_; }
    // Makes the images anew for the window's current framebuffer size (after a resize, or when present
    // reported them out of date). A zero size (a minimized window) keeps the old ones.
    void recreate(vk::Extent2D framebufferSize);

    // Records `draw` (which renders into `frame`), then copies `frame`'s colour into the next window image,
    // presents it and waits for the frame to finish. Returns false when the images no longer match the
    // window (call recreate and draw again; the frame may not have been shown). With `screenshot`, the
    // presented image is also copied back, as sRGB-encoded RGBA.
    bool present(const RenderTarget& frame, const std::function<void(const vk::raii::CommandBuffer&)>& draw,
                 Image* screenshot = nullptr);

private:
    void createImages(vk::Extent2D framebufferSize);

    const Context* context_;
    vk::raii::SurfaceKHR surface_{nullptr};
    vk::raii::SwapchainKHR swapchain_{nullptr};
    std::vector<vk::Image> images_;
    vk::Format format_ = vk::Format::eUndefined;
    vk::ColorSpaceKHR colorSpace_ = vk::ColorSpaceKHR::eSrgbNonlinear;
    vk::Extent2D extent_{};
    vk::raii::Semaphore acquired_{nullptr};
    std::vector<vk::raii::Semaphore>
        rendered_; // one per image: the presentation engine may still hold the last
};

} // namespace texgraph
