#include "texgraph/gpu/render_target.hpp"

#include "texel_format.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"

#include <string>

namespace texgraph {

vk::Format vulkanFormat(TargetFormat format) {
    switch (format) {
    case TargetFormat::Rgba8Unorm:
        return vk::Format::eR8G8B8A8Unorm;
    case TargetFormat::Rgba8Srgb:
        return vk::Format::eR8G8B8A8Srgb;
    case TargetFormat::Rgba16F:
        return vk::Format::eR16G16B16A16Sfloat;
    case TargetFormat::Rgba32F:
        return vk::Format::eR32G32B32A32Sfloat;
    }
    return vk::Format::eR8G8B8A8Unorm;
}

vk::SampleCountFlagBits RenderTarget::sampleCount() const {
    return desc_.samples == 4 ? vk::SampleCountFlagBits::e4 : vk::SampleCountFlagBits::e1;
}

namespace {

std::vector<vk::raii::ImageView> layerViews(const Context& context, const GpuImage& image,
                                            vk::ImageAspectFlags aspect, std::uint32_t layers) {
    std::vector<vk::raii::ImageView> views;
    for (std::uint32_t layer = 0; layer < layers; ++layer)
        views.push_back(createImageView(context, image, vk::ImageViewType::e2D, aspect, layer, 1));
    return views;
}

} // namespace

RenderTarget::RenderTarget(const Context& context, const RenderTargetDesc& desc) : desc_(desc) {
    if (desc.samples != 1 && desc.samples != 4)
        throw Error("render target: " + std::to_string(desc.samples) +
                    " samples requested; only 1 and 4 are supported");
    if (desc.samples == 4 && !context.capabilities().msaa4)
        throw Error("render target: the device lacks 4x MSAA");
    if (desc.cube && desc.width != desc.height) throw Error("render target: cube-map targets must be square");
    const auto limit =
        desc.cube ? context.capabilities().maxImageDimensionCube : context.capabilities().maxImageDimension2D;
    if (desc.width == 0 || desc.height == 0 || desc.width > limit || desc.height > limit)
        throw Error("render target: " + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                    " is outside the device's 1.." + std::to_string(limit));

    const vk::Extent2D extent{desc.width, desc.height};
    const std::uint32_t layers = layerCount();
    resolved_ = GpuImage::create(
        context,
        GpuImageDesc{.format = colorFormat(),
                     .extent = extent,
                     .layers = layers,
                     .usage = vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eSampled |
                              vk::ImageUsageFlagBits::eTransferSrc | vk::ImageUsageFlagBits::eTransferDst,
                     .cubeCompatible = desc.cube});
    resolvedLayerViews_ = layerViews(context, resolved_, vk::ImageAspectFlagBits::eColor, layers);
    if (desc.samples > 1) {
        multisampled_ =
            GpuImage::create(context, GpuImageDesc{.format = colorFormat(),
                                                   .extent = extent,
                                                   .layers = layers,
                                                   .samples = sampleCount(),
                                                   .usage = vk::ImageUsageFlagBits::eColorAttachment |
                                                            vk::ImageUsageFlagBits::eTransferDst});
        multisampledLayerViews_ = layerViews(context, multisampled_, vk::ImageAspectFlagBits::eColor, layers);
    }
    if (desc.depth) {
        auto depth = std::make_shared<DepthAttachment>();
        depth->image = GpuImage::create(context, GpuImageDesc{.format = kDepthFormat,
                                                              .extent = extent,
                                                              .layers = layers,
                                                              .samples = sampleCount(),
                                                              .usage = vk::ImageUsageFlagBits::eDepthStencilAttachment});
        depth->layerViews = layerViews(context, depth->image, vk::ImageAspectFlagBits::eDepth, layers);
        depth_ = std::move(depth);
    }
    sampledView_ =
        createImageView(context, resolved_, desc.cube ? vk::ImageViewType::eCube : vk::ImageViewType::e2D,
                        vk::ImageAspectFlagBits::eColor, 0, layers);

    // A new target reads as transparent black and sits in its resting layouts, so every later transition
    // starts from a known state: colour SHADER_READ_ONLY, MSAA colour COLOR_ATTACHMENT, depth
    // DEPTH_ATTACHMENT.
    context.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        const vk::ClearColorValue black{std::array<float, 4>{0, 0, 0, 0}};
        const vk::ImageSubresourceRange all{
            .aspectMask = vk::ImageAspectFlagBits::eColor, .levelCount = 1, .layerCount = layers};
        transitionImage(cmd, *resolved_.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined,
                        vk::ImageLayout::eTransferDstOptimal);
        cmd.clearColorImage(*resolved_.image, vk::ImageLayout::eTransferDstOptimal, black, all);
        transitionImage(cmd, *resolved_.image, vk::ImageAspectFlagBits::eColor,
                        vk::ImageLayout::eTransferDstOptimal, vk::ImageLayout::eShaderReadOnlyOptimal);
        if (desc.samples > 1)
            transitionImage(cmd, *multisampled_.image, vk::ImageAspectFlagBits::eColor,
                            vk::ImageLayout::eUndefined, vk::ImageLayout::eColorAttachmentOptimal);
        if (desc.depth)
            transitionImage(cmd, *depth_->image.image, vk::ImageAspectFlagBits::eDepth, vk::ImageLayout::eUndefined,
                            vk::ImageLayout::eDepthAttachmentOptimal);
    });
}

RenderTarget::RenderTarget(const Context& context, const RenderTargetDesc& desc, const RenderTarget& depthOwner)
    : RenderTarget(context, RenderTargetDesc{desc.width, desc.height, desc.format, false, desc.samples, desc.cube}) {
    const auto& owner = depthOwner.desc_;
    if (!depthOwner.depth_ || owner.width != desc.width || owner.height != desc.height ||
        owner.samples != desc.samples || owner.cube != desc.cube)
        throw Error("render target: a shared depth attachment needs a depth owner of the same size and samples");
    desc_.depth = true;
    depth_ = depthOwner.depth_;
}

void RenderTarget::beginRendering(const vk::raii::CommandBuffer& cmd, std::uint32_t layer,
                                  const std::array<float, 4>& clearColor, bool clear) const {
    beginRendering(cmd, layer, clearColor, clear, clear);
}

void RenderTarget::beginRendering(const vk::raii::CommandBuffer& cmd, std::uint32_t layer,
                                  const std::array<float, 4>& clearColor, bool clear, bool clearDepth) const {
    if (layer >= layerCount())
        throw Error("render target: layer " + std::to_string(layer) + " does not exist");
    transitionImage(cmd, *resolved_.image, vk::ImageAspectFlagBits::eColor,
                    clear ? vk::ImageLayout::eUndefined : vk::ImageLayout::eShaderReadOnlyOptimal,
                    vk::ImageLayout::eColorAttachmentOptimal, layer, 1);
    const auto load = clear ? vk::AttachmentLoadOp::eClear : vk::AttachmentLoadOp::eLoad;
    // Depth written by an earlier pass (possibly through another colour target) is read by this one.
    if (desc_.depth)
        transitionImage(cmd, *depth_->image.image, vk::ImageAspectFlagBits::eDepth,
                        vk::ImageLayout::eDepthAttachmentOptimal, vk::ImageLayout::eDepthAttachmentOptimal, layer, 1);
    const bool msaa = desc_.samples > 1;
    const vk::RenderingAttachmentInfo color{
        .imageView = msaa ? *multisampledLayerViews_[layer] : *resolvedLayerViews_[layer],
        .imageLayout = vk::ImageLayout::eColorAttachmentOptimal,
        .resolveMode = msaa ? vk::ResolveModeFlagBits::eAverage : vk::ResolveModeFlagBits::eNone,
        .resolveImageView = msaa ? *resolvedLayerViews_[layer] : vk::ImageView{},
        .resolveImageLayout = vk::ImageLayout::eColorAttachmentOptimal,
        .loadOp = load,
        .storeOp = vk::AttachmentStoreOp::eStore,
        .clearValue = vk::ClearValue{.color = vk::ClearColorValue{clearColor}}};
    const vk::RenderingAttachmentInfo depth{
        .imageView = desc_.depth ? *depth_->layerViews[layer] : vk::ImageView{},
        .imageLayout = vk::ImageLayout::eDepthAttachmentOptimal,
        .loadOp = clearDepth ? vk::AttachmentLoadOp::eClear : vk::AttachmentLoadOp::eLoad,
        .storeOp = vk::AttachmentStoreOp::eStore,
        .clearValue = vk::ClearValue{.depthStencil = vk::ClearDepthStencilValue{1.0f, 0}}};
    cmd.beginRendering(vk::RenderingInfo{.renderArea = {{0, 0}, {desc_.width, desc_.height}},
                                         .layerCount = 1,
                                         .colorAttachmentCount = 1,
                                         .pColorAttachments = &color,
                                         .pDepthAttachment = desc_.depth ? &depth : nullptr});
    // GL's convention (y up in clip space) with a negative viewport height, so images come out upright and
    // texture-space conventions match the fixed-function reference.
    const vk::Viewport viewport{.x = 0.0f,
                                .y = static_cast<float>(desc_.height),
                                .width = static_cast<float>(desc_.width),
                                .height = -static_cast<float>(desc_.height),
                                .minDepth = 0.0f,
                                .maxDepth = 1.0f};
    cmd.setViewport(0, viewport);
    cmd.setScissor(0, vk::Rect2D{{0, 0}, {desc_.width, desc_.height}});
}

void RenderTarget::endRendering(const vk::raii::CommandBuffer& cmd, std::uint32_t layer) const {
    cmd.endRendering();
    transitionImage(cmd, *resolved_.image, vk::ImageAspectFlagBits::eColor,
                    vk::ImageLayout::eColorAttachmentOptimal, vk::ImageLayout::eShaderReadOnlyOptimal, layer,
                    1);
}

Image readback(const Context& context, const RenderTarget& target, std::uint32_t layer) {
    const auto format = texelFormatOf(target.colorFormat());
    if (!format) throw Error("readback: unsupported target format");
    const auto& desc = target.desc();
    const vk::DeviceSize size =
        static_cast<vk::DeviceSize>(desc.width) * desc.height * format->bytesPerTexel();
    const auto buffer = GpuBuffer::create(context, size, vk::BufferUsageFlagBits::eTransferDst, true);
    const auto image = *target.colorImage().image;
    context.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        transitionImage(cmd, image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eShaderReadOnlyOptimal,
                        vk::ImageLayout::eTransferSrcOptimal, layer, 1);
        cmd.copyImageToBuffer(
            image, vk::ImageLayout::eTransferSrcOptimal, *buffer.buffer,
            vk::BufferImageCopy{.imageSubresource = {.aspectMask = vk::ImageAspectFlagBits::eColor,
                                                     .mipLevel = 0,
                                                     .baseArrayLayer = layer,
                                                     .layerCount = 1},
                                .imageExtent = {desc.width, desc.height, 1}});
        transitionImage(cmd, image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eTransferSrcOptimal,
                        vk::ImageLayout::eShaderReadOnlyOptimal, layer, 1);
        const vk::MemoryBarrier2 toHost{.srcStageMask = vk::PipelineStageFlagBits2::eTransfer,
                                        .srcAccessMask = vk::AccessFlagBits2::eTransferWrite,
                                        .dstStageMask = vk::PipelineStageFlagBits2::eHost,
                                        .dstAccessMask = vk::AccessFlagBits2::eHostRead};
        cmd.pipelineBarrier2(vk::DependencyInfo{.memoryBarrierCount = 1, .pMemoryBarriers = &toHost});
    });
    return unpackTexels(std::span(static_cast<const std::byte*>(buffer.mapped), size),
                        static_cast<int>(desc.width), static_cast<int>(desc.height), *format);
}

} // namespace texgraph
