// One primary command buffer and fence, made once and reused by every frame: recording a frame allocates
// nothing.
#pragma once

#include <vulkan/vulkan_raii.hpp>

namespace texgraph {

class Context;

class FrameCommands {
public:
    // Starts recording the frame (after the previous one has finished: submit waits).
    const vk::raii::CommandBuffer& begin(const Context& context);
    // Ends recording, submits to the context's queue and waits for the frame to finish.
    void submitAndWait(const Context& context);

private:
    vk::raii::CommandPool pool_{nullptr};
    vk::raii::CommandBuffer buffer_{nullptr};
    vk::raii::Fence fence_{nullptr};
};

} // namespace texgraph
