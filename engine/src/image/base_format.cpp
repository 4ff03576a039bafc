// The single table of OpenGL base formats: name, channels kept on the GPU, and the swizzle that restores
// the fixed-function (Cs, As) values from them.
#include "texgraph/base_format.hpp"

#include <stdexcept>

namespace texgraph {

namespace {

using S = SwizzleSource;

// RGB keeps four channels because Vulkan's three-channel 8-bit formats are rarely supported for sampling.
constexpr std::array<BaseFormatInfo, 6> baseFormats{{
    {BaseFormat::Alpha, "ALPHA", 1, {S::Zero, S::Zero, S::Zero, S::Channel0}},
    {BaseFormat::Luminance, "LUMINANCE", 1, {S::Channel0, S::Channel0, S::Channel0, S::One}},
    {BaseFormat::LuminanceAlpha, "LUMINANCE_ALPHA", 2, {S::Channel0, S::Channel0, S::Channel0, S::Channel1}},
    {BaseFormat::Intensity, "INTENSITY", 1, {S::Channel0, S::Channel0, S::Channel0, S::Channel0}},
    {BaseFormat::Rgb, "RGB", 4, {S::Channel0, S::Channel1, S::Channel2, S::One}},
    {BaseFormat::Rgba, "RGBA", 4, {S::Channel0, S::Channel1, S::Channel2, S::Channel3}},
}};

} // namespace

const BaseFormatInfo& baseFormatInfo(BaseFormat format) {
    for (const BaseFormatInfo& info : baseFormats)
        if (info.format == format) return info;
    throw std::invalid_argument("baseFormatInfo: not a BaseFormat value");
}

int sourceChannelOf(const BaseFormatInfo& info, int storedChannel) {
    const auto source = static_cast<SwizzleSource>(static_cast<int>(SwizzleSource::Channel0) + storedChannel);
    const bool readByColor =
        info.swizzle[0] == source || info.swizzle[1] == source || info.swizzle[2] == source;
    const bool readByAlpha = info.swizzle[3] == source;
    return readByAlpha && !readByColor ? 3 : storedChannel;
}

// Names are matched exactly, in the OpenGL spelling.
std::optional<BaseFormat> baseFormatFromName(std::string_view name) {
    for (const BaseFormatInfo& info : baseFormats)
        if (info.name == name) return info.format;
    return std::nullopt;
}

} // namespace texgraph
