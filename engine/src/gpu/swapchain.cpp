#include "texgraph/gpu/swapchain.hpp"

#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/render_target.hpp"

#include <algorithm>
#include <cstring>

namespace texgraph {
namespace {

// sRGB formats first, so that the frame's sRGB bytes are shown as they are; then whatever the surface has.
vk::SurfaceFormatKHR chooseFormat(const std::vector<vk::SurfaceFormatKHR>& formats) {
    for (const vk::Format wanted : {vk::Format::eB8G8R8A8Srgb, vk::Format::eR8G8B8A8Srgb})
        for (const auto& format : formats)
            if (format.format == wanted && format.colorSpace == vk::ColorSpaceKHR::eSrgbNonlinear)
                return format;
    if (formats.empty()) throw Error("the window's surface offers no image format");
    return formats.front();
}

bool isBgra(vk::Format format) {
    return format == vk::Format::eB8G8R8A8Srgb || format == vk::Format::eB8G8R8A8Unorm;
}

} // namespace

Swapchain::Swapchain(const Context& context, vk::SurfaceKHR surface, vk::Extent2D framebufferSize)
    : context_(&context), surface_(context.instance(), surface) {
    if (!context.physicalDevice().getSurfaceSupportKHR(context.queueFamily(), *surface_))
        throw Error("the Vulkan device's queue cannot present to this window");
    acquired_ = vk::raii::Semaphore(context.device(), vk::SemaphoreCreateInfo{});
    createImages(framebufferSize);
}

Swapchain::~Swapchain() {
    if (*swapchain_) context_->device().waitIdle();
}

void Swapchain::recreate(vk::Extent2D framebufferSize) {
    if (framebufferSize.width == 0 || framebufferSize.height == 0) return;
    context_->device().waitIdle();
    createImages(framebufferSize);
}

void Swapchain::createImages(vk::Extent2D framebufferSize) {
    const auto& physical = context_->physicalDevice();
    const auto capabilities = physical.getSurfaceCapabilitiesKHR(*surface_);
    const auto surfaceFormat = chooseFormat(physical.getSurfaceFormatsKHR(*surface_));
    const vk::ImageUsageFlags usage =
        vk::ImageUsageFlagBits::eTransferDst | vk::ImageUsageFlagBits::eTransferSrc;
    if ((capabilities.supportedUsageFlags & usage) != usage)
        throw Error("the window's images cannot be copied to and from");
    // The surface decides the size when it knows it; otherwise the framebuffer's, within its limits.
    vk::Extent2D extent = capabilities.currentExtent;
    if (extent.width == 0xFFFFFFFFu)
        extent = vk::Extent2D{.width = std::clamp(framebufferSize.width, capabilities.minImageExtent.width,
                                                  capabilities.maxImageExtent.width),
                              .height = std::clamp(framebufferSize.height, capabilities.minImageExtent.height,
                                                   capabilities.maxImageExtent.height)};
    std::uint32_t count = capabilities.minImageCount + 1;
    if (capabilities.maxImageCount > 0) count = std::min(count, capabilities.maxImageCount);
    const vk::SwapchainCreateInfoKHR info{.surface = *surface_,
                                          .minImageCount = count,
                                          .imageFormat = surfaceFormat.format,
                                          .imageColorSpace = surfaceFormat.colorSpace,
                                          .imageExtent = extent,
                                          .imageArrayLayers = 1,
                                          .imageUsage = usage,
                                          .imageSharingMode = vk::SharingMode::eExclusive,
                                          .preTransform = capabilities.currentTransform,
                                          .compositeAlpha = vk::CompositeAlphaFlagBitsKHR::eOpaque,
                                          .presentMode = vk::PresentModeKHR::eFifo, // always available
                                          .clipped = VK_TRUE,
                                          .oldSwapchain = *swapchain_};
    vk::raii::SwapchainKHR replacement(context_->device(), info);
    swapchain_ = std::move(replacement);
    images_ = swapchain_.getImages();
    format_ = surfaceFormat.format;
    colorSpace_ = surfaceFormat.colorSpace;
    extent_ = extent;
    rendered_.clear();
    for (std::size_t i = 0; i < images_.size(); ++i)
        rendered_.emplace_back(context_->device(), vk::SemaphoreCreateInfo{});
}

bool Swapchain::present(const RenderTarget& frame,
                        const std::function<void(const vk::raii::CommandBuffer&)>& draw, Image* screenshot) {
    std::uint32_t index = 0;
    try {
        const auto [result, acquired] = swapchain_.acquireNextImage(UINT64_MAX, *acquired_, nullptr);
        if (result != vk::Result::eSuccess && result != vk::Result::eSuboptimalKHR) return false;
        index = acquired;
    } catch (const vk::OutOfDateKHRError&) {
        return false;
    }
    const vk::Image target = images_[index];
    const auto& source = frame.colorImage();
    const vk::Extent2D sourceSize = source.desc.extent;
    GpuBuffer readback;
    if (screenshot)
        readback = GpuBuffer::create(*context_, vk::DeviceSize(extent_.width) * extent_.height * 4,
                                     vk::BufferUsageFlagBits::eTransferDst, true);
    context_->submitAndWait(
        [&](const vk::raii::CommandBuffer& cmd) {
            draw(cmd);
            const auto color = vk::ImageAspectFlagBits::eColor;
            transitionImage(cmd, *source.image, color, vk::ImageLayout::eShaderReadOnlyOptimal,
                            vk::ImageLayout::eTransferSrcOptimal, 0, 1);
            transitionImage(cmd, target, color, vk::ImageLayout::eUndefined,
                            vk::ImageLayout::eTransferDstOptimal);
            const vk::ImageSubresourceLayers layer{
                .aspectMask = color, .mipLevel = 0, .baseArrayLayer = 0, .layerCount = 1};
            const vk::ImageBlit region{
                .srcSubresource = layer,
                .srcOffsets = std::array{vk::Offset3D{0, 0, 0},
                                         vk::Offset3D{static_cast<std::int32_t>(sourceSize.width),
                                                      static_cast<std::int32_t>(sourceSize.height), 1}},
                .dstSubresource = layer,
                .dstOffsets = std::array{vk::Offset3D{0, 0, 0},
                                         vk::Offset3D{static_cast<std::int32_t>(extent_.width),
                                                      static_cast<std::int32_t>(extent_.height), 1}}};
            cmd.blitImage(*source.image, vk::ImageLayout::eTransferSrcOptimal, target,
                          vk::ImageLayout::eTransferDstOptimal, region, vk::Filter::eLinear);
            transitionImage(cmd, *source.image, color, vk::ImageLayout::eTransferSrcOptimal,
                            vk::ImageLayout::eShaderReadOnlyOptimal, 0, 1);
            vk::ImageLayout layout = vk::ImageLayout::eTransferDstOptimal;
            if (screenshot) {
                transitionImage(cmd, target, color, layout, vk::ImageLayout::eTransferSrcOptimal);
                layout = vk::ImageLayout::eTransferSrcOptimal;
                cmd.copyImageToBuffer(target, layout, *readback.buffer,
                                      vk::BufferImageCopy{.imageSubresource = layer,
                                                          .imageExtent = {extent_.width, extent_.height, 1}});
            }
            transitionImage(cmd, target, color, layout, vk::ImageLayout::ePresentSrcKHR);
        },
        SubmitSync{.wait = *acquired_,
                   .waitStage = vk::PipelineStageFlagBits2::eAllCommands,
                   .signal = *rendered_[index]});
    if (screenshot) {
        *screenshot = Image(static_cast<int>(extent_.width), static_cast<int>(extent_.height), 4,
                            ColorSpace::Srgb, Precision::U8);
        const auto* bytes = static_cast<const std::uint8_t*>(readback.mapped);
        const bool bgra = isBgra(format_);
        for (std::size_t p = 0; p < std::size_t(extent_.width) * extent_.height; ++p)
            for (int c = 0; c < 4; ++c) {
                const int stored = bgra && c < 3 ? 2 - c : c;
                screenshot->pixels[p * 4 + static_cast<std::size_t>(c)] =
                    bytes[p * 4 + static_cast<std::size_t>(stored)] / 255.0f;
            }
    }
    const vk::SwapchainKHR swapchain = *swapchain_;
    const vk::Semaphore rendered = *rendered_[index];
    try {
        const auto result = context_->queue().presentKHR(vk::PresentInfoKHR{.waitSemaphoreCount = 1,
                                                                            .pWaitSemaphores = &rendered,
                                                                            .swapchainCount = 1,
                                                                            .pSwapchains = &swapchain,
                                                                            .pImageIndices = &index});
        return result == vk::Result::eSuccess;
    } catch (const vk::OutOfDateKHRError&) {
        return false;
    }
}

} // namespace texgraph
