// A sampled texture on the device, made from CPU images. The base format decides the stored channels and the
// view swizzle (so shaders read what the fixed-function tables assume); the image's colour space decides
// between *_SRGB and *_UNORM formats, so sRGB colour textures are decoded to linear by the sampler.
#pragma once

#include "texgraph/base_format.hpp"
#include "texgraph/gpu/gpu_memory.hpp"
#include "texgraph/image.hpp"
#include "texgraph/mipmap.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

namespace texgraph {

class Context;

// What to do with an image larger than the device's maximum dimension.
enum class OversizePolicy {
    Error,     // throw texgraph::Error naming the sizes
    Downscale, // halve it (box filter) until it fits, and print a warning on stderr
};

struct TextureDesc {
    BaseFormat baseFormat = BaseFormat::Rgba;
    bool mipmaps = true;   // a full chain generated on the CPU (sRGB-aware); false: level 0 only
    MipOptions mipOptions; // how the chain's alpha is made (mipmap.hpp)
    OversizePolicy oversize = OversizePolicy::Error;
    std::string name; // for messages, e.g. the file it came from
};

class Texture {
public:
    // A 2D texture from one image (fitted to the device's limit as `desc` says) and, with desc.mipmaps,
    // its mip chain.
    static Texture create2D(const Context& context, const Image& image, const TextureDesc& desc);
    // The levels create2D makes below `image` (none without desc.mipmaps), for create2DFromLevels: CPU work
    // only, safe to run for several images at once (a scene's textures in parallel). An image over the
    // device's limit is an error here whatever desc.oversize says.
    static std::vector<Image> levelsBelow2D(const Context& context, const Image& image,
                                            const TextureDesc& desc);
    // A 2D texture whose levels are given (level 0 first); each level must halve the previous one.
    static Texture create2DFromLevels(const Context& context, std::span<const Image> levels,
                                      const TextureDesc& desc);
    // The same with level 0 apart from the rest, so that a large image is uploaded without being copied.
    static Texture create2DFromLevels(const Context& context, const Image& base, std::span<const Image> below,
                                      const TextureDesc& desc);
    // A cube map from six square faces in Vulkan order +X, -X, +Y, -Y, +Z, -Z.
    static Texture createCube(const Context& context, std::span<const Image, 6> faces,
                              const TextureDesc& desc);
    // A cube map whose levels are given: six faces (Vulkan order), each its levels from the largest, every
    // level halving the previous one (prefiltered environments, where level k is a rougher lobe, not a
    // box-filtered copy).
    static Texture createCubeFromLevels(const Context& context, std::span<const std::vector<Image>, 6> faces,
                                        const TextureDesc& desc);

    const vk::raii::ImageView& view() const { return view_; }
    vk::Format format() const { return image_.desc.format; }
    std::uint32_t width() const { return image_.desc.extent.width; }
    std::uint32_t height() const { return image_.desc.extent.height; }
    std::uint32_t mipLevels() const { return image_.desc.mipLevels; }
    bool isCube() const { return image_.desc.cubeCompatible; }
    BaseFormat baseFormat() const { return baseFormat_; }
    ColorSpace colorSpace() const { return colorSpace_; }
    // The custom border colour a sampler must carry so that CLAMP_TO_BORDER on this texture's view returns
    // OpenGL's `border` (RGBA) converted to the base format. Devices apply the view's swizzle to a custom
    // border colour (lavapipe does; VK_EXT_border_color_swizzle defines it so), so a view that keeps
    // ALPHA's A or LUMINANCE_ALPHA's A in a stored R or G channel needs the border put there first.
    std::array<float, 4> borderColorForView(const std::array<float, 4>& border) const;

private:
    Texture() = default;
    GpuImage image_;
    vk::raii::ImageView view_{nullptr};
    BaseFormat baseFormat_ = BaseFormat::Rgba;
    ColorSpace colorSpace_ = ColorSpace::Srgb;
    std::array<SwizzleSource, 4> swizzle_{SwizzleSource::Channel0, SwizzleSource::Channel1,
                                          SwizzleSource::Channel2, SwizzleSource::Channel3};
};

} // namespace texgraph
