// Offscreen targets that passes render into and that tests and programs read back: a colour attachment
// (RGBA8 UNORM or SRGB, RGBA16F, RGBA32F), an optional depth attachment, optional 4x MSAA resolved into the
// single-sample colour image, and cube-map targets (6 layers, one attachment view per face, sampled as a
// cube).
#pragma once

#include "texgraph/gpu/gpu_memory.hpp"
#include "texgraph/image.hpp"

#include <cstdint>
#include <memory>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

namespace texgraph {

class Context;

enum class TargetFormat { Rgba8Unorm, Rgba8Srgb, Rgba16F, Rgba32F };

struct RenderTargetDesc {
    std::uint32_t width = 256;
    std::uint32_t height = 256;
    TargetFormat format = TargetFormat::Rgba8Srgb;
    bool depth = true;
    std::uint32_t samples = 1; // 1 or 4
    bool cube = false;         // 6 layers; width must equal height
    bool operator==(const RenderTargetDesc&) const = default;
};

vk::Format vulkanFormat(TargetFormat format);
inline constexpr vk::Format kDepthFormat = vk::Format::eD32Sfloat;

class RenderTarget {
public:
    RenderTarget(const Context& context, const RenderTargetDesc& desc);
    // A colour target that renders with `depthOwner`'s depth attachment (same size, samples and layers), so
    // that multi-pass stages written to different colour targets can all test depth EQUAL against one buffer.
    RenderTarget(const Context& context, const RenderTargetDesc& desc, const RenderTarget& depthOwner);

    const RenderTargetDesc& desc() const { return desc_; }
    std::uint32_t layerCount() const { return desc_.cube ? 6u : 1u; }
    vk::Format colorFormat() const { return vulkanFormat(desc_.format); }
    vk::SampleCountFlagBits sampleCount() const;

    // Starts dynamic rendering into `layer`, clearing colour and depth; the caller records draws and calls
    // endRendering. Layouts are handled here: after endRendering the colour image is ready to be sampled or
    // read back.
    void beginRendering(const vk::raii::CommandBuffer& cmd, std::uint32_t layer,
                        const std::array<float, 4>& clearColor, bool clear = true) const;
    // The same with colour and depth loaded or cleared independently.
    void beginRendering(const vk::raii::CommandBuffer& cmd, std::uint32_t layer,
                        const std::array<float, 4>& clearColor, bool clearColorAttachment,
                        bool clearDepthAttachment) const;
    void endRendering(const vk::raii::CommandBuffer& cmd, std::uint32_t layer) const;

    // The resolved colour image as a texture: a 2D view, or a cube view for cube targets.
    const vk::raii::ImageView& sampledView() const { return sampledView_; }
    const GpuImage& colorImage() const { return resolved_; }

private:
    RenderTargetDesc desc_;
    GpuImage resolved_;     // single-sample colour; what is sampled and read back
    GpuImage multisampled_; // MSAA colour, resolved into resolved_ at endRendering (empty for 1 sample)
    struct DepthAttachment {
        GpuImage image;
        std::vector<vk::raii::ImageView> layerViews;
    };
    std::shared_ptr<const DepthAttachment> depth_; // shared by targets made with a depth owner
    std::vector<vk::raii::ImageView> resolvedLayerViews_;
    std::vector<vk::raii::ImageView> multisampledLayerViews_;
    vk::raii::ImageView sampledView_{nullptr};
};

// Copies one layer of the target's colour image to the CPU. RGBA8 targets give U8 images (Srgb for the SRGB
// format, holding the encoded bytes), RGBA16F gives F16 and RGBA32F gives F32, all linear.
Image readback(const Context& context, const RenderTarget& target, std::uint32_t layer = 0);

} // namespace texgraph
