// The one table between CPU images (float values, a precision, a colour space) and Vulkan texel formats:
// which format stores N channels at a precision, and how texels are packed into and unpacked from bytes.
#pragma once

#include "texgraph/image.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>
#include <vulkan/vulkan.hpp>

namespace texgraph {

struct TexelFormat {
    vk::Format format = vk::Format::eUndefined;
    int channels = 4;
    Precision precision = Precision::U8;
    ColorSpace colorSpace = ColorSpace::Linear; // Srgb only for 8-bit *_SRGB formats
    int bytesPerTexel() const;
};

// The format storing `channels` channels at `precision`; sRGB exists only for 8-bit formats (other precisions
// store linear values). nullopt when there is no such Vulkan format.
std::optional<TexelFormat> texelFormatFor(int channels, Precision precision, ColorSpace colorSpace);
// The reverse lookup, for readback.
std::optional<TexelFormat> texelFormatOf(vk::Format format);

// Stand-ins for a missing source channel when packing.
inline constexpr int kSourceZero = -1;
inline constexpr int kSourceOne = -2;

// Packs `image` into `out` (exactly its texels' bytes) in `format`; stored channel i takes image channel
// sourceChannel[i], or a constant.
void packTexelsInto(std::span<std::byte> out, const Image& image, const TexelFormat& format,
                    const std::array<int, 4>& sourceChannel);
// Packs `image` into `format`'s bytes; stored channel i takes image channel sourceChannel[i], or a constant.
std::vector<std::byte> packTexels(const Image& image, const TexelFormat& format,
                                  const std::array<int, 4>& sourceChannel);
// Unpacks tightly packed texels into an image with the format's channels, precision and colour space.
Image unpackTexels(std::span<const std::byte> bytes, int width, int height, const TexelFormat& format);

} // namespace texgraph
