#include "texgraph/gpu/sampler_cache.hpp"

#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"

#include <string>

namespace texgraph {
namespace {

vk::Filter toVk(Filter filter) {
    return filter == Filter::Nearest ? vk::Filter::eNearest : vk::Filter::eLinear;
}

vk::SamplerAddressMode toVk(Wrap wrap) {
    switch (wrap) {
    case Wrap::Repeat:
        return vk::SamplerAddressMode::eRepeat;
    case Wrap::MirroredRepeat:
        return vk::SamplerAddressMode::eMirroredRepeat;
    case Wrap::ClampToEdge:
        return vk::SamplerAddressMode::eClampToEdge;
    case Wrap::ClampToBorder:
        return vk::SamplerAddressMode::eClampToBorder;
    }
    return vk::SamplerAddressMode::eRepeat;
}

bool usesBorder(const SamplerDesc& desc) {
    return desc.wrapU == Wrap::ClampToBorder || desc.wrapV == Wrap::ClampToBorder ||
           desc.wrapW == Wrap::ClampToBorder;
}

// The six border colours Vulkan has without the extension.
std::optional<vk::BorderColor> builtinBorder(const std::array<float, 4>& c) {
    if (c == std::array<float, 4>{0, 0, 0, 0}) return vk::BorderColor::eFloatTransparentBlack;
    if (c == std::array<float, 4>{0, 0, 0, 1}) return vk::BorderColor::eFloatOpaqueBlack;
    if (c == std::array<float, 4>{1, 1, 1, 1}) return vk::BorderColor::eFloatOpaqueWhite;
    return std::nullopt;
}

} // namespace

const vk::raii::Sampler& SamplerCache::get(const SamplerDesc& desc) {
    if (auto found = samplers_.find(desc); found != samplers_.end()) return *found->second;

    const auto& caps = context_->capabilities();
    if (desc.maxAnisotropy < 1.0f || desc.maxAnisotropy > caps.maxSamplerAnisotropy)
        throw Error("sampler anisotropy " + std::to_string(desc.maxAnisotropy) +
                    " is outside the device's 1.." + std::to_string(caps.maxSamplerAnisotropy));
    if (desc.minLod > desc.maxLod)
        throw Error("sampler minLod " + std::to_string(desc.minLod) + " exceeds maxLod " +
                    std::to_string(desc.maxLod));

    vk::SamplerCustomBorderColorCreateInfoEXT customBorder{};
    vk::BorderColor border = vk::BorderColor::eFloatTransparentBlack;
    const bool needsCustomBorder = usesBorder(desc) && !builtinBorder(desc.borderColor);
    if (usesBorder(desc)) {
        if (needsCustomBorder) {
            if (!caps.customBorderColor)
                throw Error(
                    "CLAMP_TO_BORDER with a custom border colour needs VK_EXT_custom_border_color, which "
                    "device \"" +
                    caps.deviceName + "\" lacks");
            customBorder.customBorderColor.float32 = desc.borderColor;
            customBorder.format = vk::Format::eUndefined; // customBorderColorWithoutFormat
            border = vk::BorderColor::eFloatCustomEXT;
        } else {
            border = *builtinBorder(desc.borderColor);
        }
    }
    // MipMode::None is expressed the way GL-on-Vulkan layers do it: nearest mip, clamped to level 0.
    const bool noMips = desc.mipMode == MipMode::None;
    const vk::SamplerCreateInfo info{.pNext = needsCustomBorder ? &customBorder : nullptr,
                                     .magFilter = toVk(desc.magFilter),
                                     .minFilter = toVk(desc.minFilter),
                                     .mipmapMode = desc.mipMode == MipMode::Linear
                                                       ? vk::SamplerMipmapMode::eLinear
                                                       : vk::SamplerMipmapMode::eNearest,
                                     .addressModeU = toVk(desc.wrapU),
                                     .addressModeV = toVk(desc.wrapV),
                                     .addressModeW = toVk(desc.wrapW),
                                     .mipLodBias = desc.lodBias,
                                     .anisotropyEnable = desc.maxAnisotropy > 1.0f,
                                     .maxAnisotropy = desc.maxAnisotropy,
                                     .compareEnable = VK_FALSE,
                                     .minLod = noMips ? 0.0f : desc.minLod,
                                     .maxLod = noMips ? 0.25f : desc.maxLod,
                                     .borderColor = border,
                                     .unnormalizedCoordinates = VK_FALSE};
    auto sampler = std::make_unique<vk::raii::Sampler>(context_->device(), info);
    return *samplers_.emplace(desc, std::move(sampler)).first->second;
}

} // namespace texgraph
