#include "frame_commands.hpp"

#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"

namespace texgraph {

const vk::raii::CommandBuffer& FrameCommands::begin(const Context& context) {
    const auto& device = context.device();
    if (!*pool_) {
        pool_ = vk::raii::CommandPool(
            device, vk::CommandPoolCreateInfo{.flags = vk::CommandPoolCreateFlagBits::eResetCommandBuffer,
                                              .queueFamilyIndex = context.queueFamily()});
        vk::raii::CommandBuffers buffers(
            device, vk::CommandBufferAllocateInfo{.commandPool = *pool_,
                                                  .level = vk::CommandBufferLevel::ePrimary,
                                                  .commandBufferCount = 1});
        buffer_ = std::move(buffers.front());
        fence_ = vk::raii::Fence(device, vk::FenceCreateInfo{});
    }
    buffer_.reset(); // also ends a recording an exception left open
    buffer_.begin(vk::CommandBufferBeginInfo{.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
    return buffer_;
}

void FrameCommands::submitAndWait(const Context& context) {
    buffer_.end();
    const vk::CommandBufferSubmitInfo commands{.commandBuffer = *buffer_};
    context.queue().submit2(vk::SubmitInfo2{.commandBufferInfoCount = 1, .pCommandBufferInfos = &commands},
                            *fence_);
    const vk::Result waited = context.device().waitForFences(*fence_, VK_TRUE, UINT64_MAX);
    context.device().resetFences(*fence_);
    if (waited != vk::Result::eSuccess) throw Error("waiting for a Vulkan submission failed");
}

} // namespace texgraph
