#include "texgraph/gpu/texture.hpp"

#include "reference/reference_sampling.hpp"
#include "texel_format.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/mipmap.hpp"
#include "util/huge_pages.hpp"

#include <array>
#include <iostream>
#include <string>
#include <vector>

namespace texgraph {
namespace {

// How one base format is laid out for one image: the Vulkan format, which image channel feeds each stored
// channel, and the view swizzle.
struct StoredLayout {
    TexelFormat format;
    std::array<int, 4> sourceChannel{kSourceZero, kSourceZero, kSourceZero, kSourceZero};
    vk::ComponentMapping swizzle;
    std::array<SwizzleSource, 4> swizzleSources{}; // the same, as the base-format table writes it
};

int alphaChannelOf(const Image& image) {
    return image.channels == 2 || image.channels == 4 ? image.channels - 1 : -1;
}

vk::ComponentSwizzle toVk(SwizzleSource source) {
    switch (source) {
    case SwizzleSource::Channel0:
        return vk::ComponentSwizzle::eR;
    case SwizzleSource::Channel1:
        return vk::ComponentSwizzle::eG;
    case SwizzleSource::Channel2:
        return vk::ComponentSwizzle::eB;
    case SwizzleSource::Channel3:
        return vk::ComponentSwizzle::eA;
    case SwizzleSource::Zero:
        return vk::ComponentSwizzle::eZero;
    case SwizzleSource::One:
        return vk::ComponentSwizzle::eOne;
    }
    return vk::ComponentSwizzle::eIdentity;
}

StoredLayout layoutFor(const Context& context, const Image& image, BaseFormat base, const std::string& name) {
    const auto& info = baseFormatInfo(base);
    const int alpha = alphaChannelOf(image);
    const int alphaOrOne = alpha >= 0 ? alpha : kSourceOne; // a one-channel image used as ALPHA is the mask
    const int green = image.channels >= 3 ? 1 : 0; // a grey image used as RGB repeats its one channel
    const int blue = image.channels >= 3 ? 2 : 0;

    StoredLayout layout;
    auto swizzle = info.swizzle;
    switch (base) {
    case BaseFormat::Alpha:
        layout.sourceChannel = {alpha >= 0 ? alpha : 0, kSourceZero, kSourceZero, kSourceZero};
        break;
    case BaseFormat::Luminance:
    case BaseFormat::Intensity:
        layout.sourceChannel = {0, kSourceZero, kSourceZero, kSourceZero};
        break;
    case BaseFormat::LuminanceAlpha:
        layout.sourceChannel = {0, alphaOrOne, kSourceZero, kSourceZero};
        break;
    case BaseFormat::Rgb:
        layout.sourceChannel = {0, green, blue, kSourceOne};
        break;
    case BaseFormat::Rgba:
        layout.sourceChannel = {0, green, blue, alphaOrOne};
        break;
    }
    // Only luminance and colour are ever sRGB-encoded; alpha and intensity (which feeds alpha) are linear.
    const ColorSpace colorSpace =
        (base == BaseFormat::Alpha || base == BaseFormat::Intensity) ? ColorSpace::Linear : image.colorSpace;

    auto format = texelFormatFor(info.storedChannels, image.precision, colorSpace);
    if (!format || !context.supportsSampledLinear(format->format)) {
        // Narrow formats (R8_SRGB, R8G8_SRGB, ...) are optional: widen to four channels. An _SRGB format
        // decodes R, G and B but never A, so a second stored channel that holds alpha moves to A.
        if (info.storedChannels == 2) {
            layout.sourceChannel = {layout.sourceChannel[0], kSourceZero, kSourceZero,
                                    layout.sourceChannel[1]};
            for (auto& s : swizzle)
                if (s == SwizzleSource::Channel1) s = SwizzleSource::Channel3;
        }
        format = texelFormatFor(4, image.precision, colorSpace);
        if (!format || !context.supportsSampledLinear(format->format))
            throw Error(name + ": the device cannot sample a " + std::string(info.name) +
                        " texture at this precision");
    }
    layout.format = *format;
    layout.swizzle = vk::ComponentMapping{
        .r = toVk(swizzle[0]), .g = toVk(swizzle[1]), .b = toVk(swizzle[2]), .a = toVk(swizzle[3])};
    layout.swizzleSources = swizzle;
    return layout;
}

// Applies the oversize policy; returns the image to use (possibly a smaller mip of the input).
Image fitToDevice(Image image, std::uint32_t limit, const TextureDesc& desc) {
    const auto largest = static_cast<std::uint32_t>(std::max(image.width, image.height));
    if (largest <= limit) return image;
    const std::string what = (desc.name.empty() ? std::string("texture") : desc.name) + " is " +
                             std::to_string(image.width) + "x" + std::to_string(image.height) +
                             ", larger than the device's maximum of " + std::to_string(limit);
    if (desc.oversize == OversizePolicy::Error) throw Error(what);
    for (auto& level : generateMipChain(std::move(image)))
        if (static_cast<std::uint32_t>(std::max(level.width, level.height)) <= limit) {
            std::cerr << "texgraph: warning: " << what << "; downscaled to " << level.width << "x"
                      << level.height << "\n";
            return level;
        }
    throw Error(what); // unreachable: the 1x1 level always fits
}

// One layer's levels, level 0 first; pointers, so that a caller's large base image is never copied.
using LevelList = std::vector<const Image*>;

LevelList levelList(std::span<const Image> levels) {
    LevelList list;
    for (const Image& level : levels)
        list.push_back(&level);
    return list;
}

void checkLevels(const LevelList& levels, const std::string& name) {
    if (levels.empty()) throw Error(name + ": no image levels given");
    for (std::size_t i = 1; i < levels.size(); ++i)
        if (levels[i]->width != std::max(1, levels[i - 1]->width / 2) ||
            levels[i]->height != std::max(1, levels[i - 1]->height / 2) ||
            levels[i]->channels != levels[0]->channels)
            throw Error(name + ": mip level " + std::to_string(i) + " does not halve level " +
                        std::to_string(i - 1));
}

// Copies every level of every layer from one staging buffer, packed straight into its mapped memory, then
// leaves the image ready for sampling.
void upload(const Context& context, const GpuImage& image, std::span<const LevelList> layers,
            const StoredLayout& layout) {
    const auto texelBytes = static_cast<vk::DeviceSize>(layout.format.bytesPerTexel());
    std::vector<vk::BufferImageCopy> copies;
    vk::DeviceSize size = 0;
    for (std::uint32_t layer = 0; layer < layers.size(); ++layer)
        for (std::uint32_t level = 0; level < layers[layer].size(); ++level) {
            const Image& source = *layers[layer][level];
            copies.push_back(
                vk::BufferImageCopy{.bufferOffset = size,
                                    .imageSubresource = {.aspectMask = vk::ImageAspectFlagBits::eColor,
                                                         .mipLevel = level,
                                                         .baseArrayLayer = layer,
                                                         .layerCount = 1},
                                    .imageExtent = {static_cast<std::uint32_t>(source.width),
                                                    static_cast<std::uint32_t>(source.height), 1}});
            size += static_cast<vk::DeviceSize>(source.width) * source.height * texelBytes;
            size = (size + 15) & ~vk::DeviceSize{15}; // keep offsets texel-aligned
        }
    const auto buffer = GpuBuffer::create(context, size, vk::BufferUsageFlagBits::eTransferSrc, true);
    auto* staging = static_cast<std::byte*>(buffer.mapped);
    adviseHugePages(staging,
                    size); // where the driver has not touched the mapping, packing is its first touch
    std::size_t copy = 0;
    for (const auto& levels : layers)
        for (const Image* level : levels) {
            const Image& source = *level;
            const vk::DeviceSize offset = copies[copy++].bufferOffset;
            packTexelsInto(
                {staging + offset, static_cast<std::size_t>(source.width) * source.height * texelBytes},
                source, layout.format, layout.sourceChannel);
        }
    context.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        transitionImage(cmd, *image.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined,
                        vk::ImageLayout::eTransferDstOptimal);
        cmd.copyBufferToImage(*buffer.buffer, *image.image, vk::ImageLayout::eTransferDstOptimal, copies);
        transitionImage(cmd, *image.image, vk::ImageAspectFlagBits::eColor,
                        vk::ImageLayout::eTransferDstOptimal, vk::ImageLayout::eShaderReadOnlyOptimal);
    });
}

} // namespace

std::vector<Image> Texture::levelsBelow2D(const Context& context, const Image& image,
                                          const TextureDesc& desc) {
    const std::string name = desc.name.empty() ? "texture" : desc.name;
    if (image.empty()) throw Error(name + ": the image is empty");
    const auto limit = context.capabilities().maxImageDimension2D;
    if (static_cast<std::uint32_t>(std::max(image.width, image.height)) > limit)
        throw Error(name + " is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                    ", larger than the device's maximum of " + std::to_string(limit));
    return desc.mipmaps ? generateMipLevelsBelow(image, desc.mipOptions) : std::vector<Image>{};
}

Texture Texture::create2D(const Context& context, const Image& image, const TextureDesc& desc) {
    const auto limit = context.capabilities().maxImageDimension2D;
    if (static_cast<std::uint32_t>(std::max(image.width, image.height)) <= limit)
        return create2DFromLevels(context, image, levelsBelow2D(context, image, desc), desc);
    const Image fitted = fitToDevice(image, limit, desc);
    return create2DFromLevels(context, fitted, levelsBelow2D(context, fitted, desc), desc);
}

Texture Texture::create2DFromLevels(const Context& context, std::span<const Image> levels,
                                    const TextureDesc& desc) {
    if (levels.empty()) throw Error((desc.name.empty() ? "texture" : desc.name) + ": no image levels given");
    return create2DFromLevels(context, levels[0], levels.subspan(1), desc);
}

Texture Texture::create2DFromLevels(const Context& context, const Image& base, std::span<const Image> below,
                                    const TextureDesc& desc) {
    const std::string name = desc.name.empty() ? "texture" : desc.name;
    LevelList levels = levelList(below);
    levels.insert(levels.begin(), &base);
    checkLevels(levels, name);
    const auto limit = context.capabilities().maxImageDimension2D;
    if (static_cast<std::uint32_t>(std::max(base.width, base.height)) > limit)
        throw Error(name + " is larger than the device's maximum of " + std::to_string(limit));
    const auto layout = layoutFor(context, base, desc.baseFormat, name);
    Texture texture;
    texture.baseFormat_ = desc.baseFormat;
    texture.colorSpace_ = layout.format.colorSpace;
    texture.swizzle_ = layout.swizzleSources;
    texture.image_ =
        GpuImage::create(context, GpuImageDesc{.format = layout.format.format,
                                               .extent = {static_cast<std::uint32_t>(base.width),
                                                          static_cast<std::uint32_t>(base.height)},
                                               .mipLevels = static_cast<std::uint32_t>(levels.size()),
                                               .usage = vk::ImageUsageFlagBits::eSampled |
                                                        vk::ImageUsageFlagBits::eTransferDst});
    upload(context, texture.image_, std::span(&levels, 1), layout);
    texture.view_ = createImageView(context, texture.image_, vk::ImageViewType::e2D,
                                    vk::ImageAspectFlagBits::eColor, 0, 1, layout.swizzle);
    return texture;
}

Texture Texture::createCube(const Context& context, std::span<const Image, 6> faces,
                            const TextureDesc& desc) {
    const std::string name = desc.name.empty() ? "cube map" : desc.name;
    for (const auto& face : faces)
        if (face.width != face.height || face.width != faces[0].width || face.channels != faces[0].channels)
            throw Error(name + ": cube faces must be square, of one size and one channel count");
    const auto limit = context.capabilities().maxImageDimensionCube;
    std::vector<std::vector<Image>> layers;
    for (const auto& face : faces) {
        Image fitted = fitToDevice(face, limit, desc);
        layers.push_back(desc.mipmaps ? generateMipChain(std::move(fitted), desc.mipOptions)
                                      : std::vector<Image>{std::move(fitted)});
    }
    return createCubeFromLevels(context, std::span<const std::vector<Image>, 6>(layers.data(), 6), desc);
}

Texture Texture::createCubeFromLevels(const Context& context, std::span<const std::vector<Image>, 6> layers,
                                      const TextureDesc& desc) {
    const std::string name = desc.name.empty() ? "cube map" : desc.name;
    for (const auto& levels : layers) {
        checkLevels(levelList(levels), name);
        if (levels.size() != layers[0].size() || levels[0].width != levels[0].height ||
            levels[0].width != layers[0][0].width || levels[0].channels != layers[0][0].channels)
            throw Error(name + ": cube faces must be square, of one size, level count and channel count");
    }
    const auto limit = context.capabilities().maxImageDimensionCube;
    if (static_cast<std::uint32_t>(layers[0][0].width) > limit)
        throw Error(name + " is larger than the device's maximum cube size of " + std::to_string(limit));
    const auto layout = layoutFor(context, layers[0][0], desc.baseFormat, name);
    Texture texture;
    texture.baseFormat_ = desc.baseFormat;
    texture.colorSpace_ = layout.format.colorSpace;
    texture.swizzle_ = layout.swizzleSources;
    const auto size = static_cast<std::uint32_t>(layers[0][0].width);
    texture.image_ =
        GpuImage::create(context, GpuImageDesc{.format = layout.format.format,
                                               .extent = {size, size},
                                               .mipLevels = static_cast<std::uint32_t>(layers[0].size()),
                                               .layers = 6,
                                               .usage = vk::ImageUsageFlagBits::eSampled |
                                                        vk::ImageUsageFlagBits::eTransferDst,
                                               .cubeCompatible = true});
    std::array<LevelList, 6> faces;
    for (std::size_t face = 0; face < 6; ++face)
        faces[face] = levelList(layers[face]);
    upload(context, texture.image_, faces, layout);
    texture.view_ = createImageView(context, texture.image_, vk::ImageViewType::eCube,
                                    vk::ImageAspectFlagBits::eColor, 0, 6, layout.swizzle);
    return texture;
}

std::array<float, 4> Texture::borderColorForView(const std::array<float, 4>& border) const {
    // OpenGL first converts the border colour to the base format (ALPHA keeps A; LUMINANCE and INTENSITY
    // take R; LUMINANCE_ALPHA takes R and A): that is the swizzle applied to the border as if it were a
    // texel (applyBaseFormat). Each stored channel then gets the converted value of the first output the
    // view's swizzle fills from it, so that the device's swizzle of the border gives the converted colour.
    const auto converted = applyBaseFormat(
        baseFormat_, {double(border[0]), double(border[1]), double(border[2]), double(border[3])});
    std::array<float, 4> stored = border; // a channel no output reads keeps the given value
    for (int channel = 3; channel >= 0; --channel)
        for (int output = 3; output >= 0; --output)
            if (swizzle_[static_cast<std::size_t>(output)] ==
                static_cast<SwizzleSource>(static_cast<int>(SwizzleSource::Channel0) + channel))
                stored[static_cast<std::size_t>(channel)] =
                    static_cast<float>(converted[static_cast<std::size_t>(output)]);
    return stored;
}

} // namespace texgraph
