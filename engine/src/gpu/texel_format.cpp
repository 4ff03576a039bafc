#include "texel_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>

// Header-only half conversion (the lookup-table variant needs libImath at link time).
#define IMATH_HALF_NO_LOOKUP_TABLE
#include <Imath/half.h>

namespace texgraph {
namespace {

const TexelFormat kFormats[] = {
    {vk::Format::eR8Unorm, 1, Precision::U8, ColorSpace::Linear},
    {vk::Format::eR8G8Unorm, 2, Precision::U8, ColorSpace::Linear},
    {vk::Format::eR8G8B8A8Unorm, 4, Precision::U8, ColorSpace::Linear},
    {vk::Format::eR8Srgb, 1, Precision::U8, ColorSpace::Srgb},
    {vk::Format::eR8G8Srgb, 2, Precision::U8, ColorSpace::Srgb},
    {vk::Format::eR8G8B8A8Srgb, 4, Precision::U8, ColorSpace::Srgb},
    {vk::Format::eR16Unorm, 1, Precision::U16, ColorSpace::Linear},
    {vk::Format::eR16G16Unorm, 2, Precision::U16, ColorSpace::Linear},
    {vk::Format::eR16G16B16A16Unorm, 4, Precision::U16, ColorSpace::Linear},
    {vk::Format::eR16Sfloat, 1, Precision::F16, ColorSpace::Linear},
    {vk::Format::eR16G16Sfloat, 2, Precision::F16, ColorSpace::Linear},
    {vk::Format::eR16G16B16A16Sfloat, 4, Precision::F16, ColorSpace::Linear},
    {vk::Format::eR32Sfloat, 1, Precision::F32, ColorSpace::Linear},
    {vk::Format::eR32G32Sfloat, 2, Precision::F32, ColorSpace::Linear},
    {vk::Format::eR32G32B32A32Sfloat, 4, Precision::F32, ColorSpace::Linear},
    {vk::Format::eR8Snorm, 1, Precision::S8, ColorSpace::Linear},
    {vk::Format::eR8G8Snorm, 2, Precision::S8, ColorSpace::Linear},
    {vk::Format::eR8G8B8A8Snorm, 4, Precision::S8, ColorSpace::Linear},
};

int bytesPerChannel(Precision precision) {
    switch (precision) {
    case Precision::U8:
    case Precision::S8:
        return 1;
    case Precision::U16:
    case Precision::F16:
        return 2;
    case Precision::F32:
        return 4;
    }
    return 4;
}

// lround(clamp(value, 0, 1) * 255), without the library call that dominated packing a large image: the
// fractional part of a float is exact, so comparing it with one half rounds half away from zero as lround
// does; NaN packs to 0, as lround's out-of-range result did.
std::uint8_t unorm8(float value) {
    if (!(value > 0.0f)) return 0;
    const float scaled = std::min(value, 1.0f) * 255.0f;
    const auto whole = static_cast<int>(scaled);
    return static_cast<std::uint8_t>(whole + (scaled - static_cast<float>(whole) >= 0.5f ? 1 : 0));
}

void storeChannel(std::byte* out, Precision precision, float value) {
    switch (precision) {
    case Precision::U8: {
        const std::uint8_t v = unorm8(value);
        std::memcpy(out, &v, 1);
        break;
    }
    case Precision::U16: {
        const auto v = static_cast<std::uint16_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 65535.0f));
        std::memcpy(out, &v, 2);
        break;
    }
    case Precision::F16: {
        const std::uint16_t v = imath_float_to_half(value);
        std::memcpy(out, &v, 2);
        break;
    }
    case Precision::F32:
        std::memcpy(out, &value, 4);
        break;
    case Precision::S8: {
        const float clamped = std::isnan(value) ? 0.0f : std::clamp(value, -1.0f, 1.0f);
        const auto v = static_cast<std::int8_t>(std::lround(clamped * 127.0f));
        std::memcpy(out, &v, 1);
        break;
    }
    }
}

float loadChannel(const std::byte* in, Precision precision) {
    switch (precision) {
    case Precision::U8: {
        std::uint8_t v;
        std::memcpy(&v, in, 1);
        return static_cast<float>(v) / 255.0f;
    }
    case Precision::U16: {
        std::uint16_t v;
        std::memcpy(&v, in, 2);
        return static_cast<float>(v) / 65535.0f;
    }
    case Precision::F16: {
        std::uint16_t v;
        std::memcpy(&v, in, 2);
        return imath_half_to_float(v);
    }
    case Precision::F32: {
        float v;
        std::memcpy(&v, in, 4);
        return v;
    }
    case Precision::S8: {
        std::int8_t v;
        std::memcpy(&v, in, 1);
        return std::max(-1.0f, static_cast<float>(v) / 127.0f);
    }
    }
    return 0.0f;
}

} // namespace

int TexelFormat::bytesPerTexel() const {
    return channels * bytesPerChannel(precision);
}

std::optional<TexelFormat> texelFormatFor(int channels, Precision precision, ColorSpace colorSpace) {
    const ColorSpace stored = precision == Precision::U8 ? colorSpace : ColorSpace::Linear;
    for (const auto& format : kFormats)
        if (format.channels == channels && format.precision == precision && format.colorSpace == stored)
            return format;
    return std::nullopt;
}

std::optional<TexelFormat> texelFormatOf(vk::Format vkFormat) {
    for (const auto& format : kFormats)
        if (format.format == vkFormat) return format;
    return std::nullopt;
}

void packTexelsInto(std::span<std::byte> out, const Image& image, const TexelFormat& format,
                    const std::array<int, 4>& sourceChannel) {
    const int texelBytes = format.bytesPerTexel();
    const int channelBytes = bytesPerChannel(format.precision);
    if (out.size() != static_cast<std::size_t>(image.width) * image.height * texelBytes)
        throw std::invalid_argument("packTexelsInto: the output does not hold the image's texels");
    std::byte* texel = out.data();
    const float* source = image.pixels.data();
    const std::size_t count = static_cast<std::size_t>(image.width) * image.height;
    // 8-bit channels all read from the image (a scene's textures): one loop without a switch per value.
    const bool plainU8 = format.precision == Precision::U8 &&
                         std::all_of(sourceChannel.begin(), sourceChannel.begin() + format.channels,
                                     [](int from) { return from >= 0; });
    if (plainU8) {
        auto* bytes = reinterpret_cast<std::uint8_t*>(out.data());
        for (std::size_t t = 0; t < count; ++t, bytes += texelBytes, source += image.channels)
            for (int c = 0; c < format.channels; ++c)
                bytes[c] = unorm8(source[sourceChannel[static_cast<std::size_t>(c)]]);
        return;
    }
    for (std::size_t t = 0; t < count; ++t) {
        for (int c = 0; c < format.channels; ++c) {
            const int from = sourceChannel[static_cast<std::size_t>(c)];
            storeChannel(texel + c * channelBytes, format.precision,
                         from == kSourceZero  ? 0.0f
                         : from == kSourceOne ? 1.0f
                                              : source[from]);
        }
        texel += texelBytes;
        source += image.channels;
    }
}

std::vector<std::byte> packTexels(const Image& image, const TexelFormat& format,
                                  const std::array<int, 4>& sourceChannel) {
    std::vector<std::byte> bytes(static_cast<std::size_t>(image.width) * image.height *
                                 format.bytesPerTexel());
    packTexelsInto(bytes, image, format, sourceChannel);
    return bytes;
}

Image unpackTexels(std::span<const std::byte> bytes, int width, int height, const TexelFormat& format) {
    Image image(width, height, format.channels, format.colorSpace, format.precision);
    const int texelBytes = format.bytesPerTexel();
    const int channelBytes = bytesPerChannel(format.precision);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::byte* texel = bytes.data() + (static_cast<std::size_t>(y) * width + x) * texelBytes;
            for (int c = 0; c < format.channels; ++c)
                image.at(x, y, c) = loadChannel(texel + c * channelBytes, format.precision);
        }
    return image;
}

} // namespace texgraph
