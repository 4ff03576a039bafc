// The six OpenGL base formats. How each feeds a combiner's (Cs, As) is the fixed-function table:
//   ALPHA (0,0,0,A) · LUMINANCE (L,L,L,1) · LUMINANCE_ALPHA (L,L,L,A) · INTENSITY (I,I,I,I) · RGB (R,G,B,1) ·
//   RGBA.
// On the GPU each is a one- to four-channel format plus an image-view swizzle, so shaders see exactly these
// values.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace texgraph {

enum class BaseFormat { Alpha, Luminance, LuminanceAlpha, Intensity, Rgb, Rgba };

// What a shader reads in each of R, G, B, A: a stored channel index, or a constant.
enum class SwizzleSource { Channel0, Channel1, Channel2, Channel3, Zero, One };

struct BaseFormatInfo {
    BaseFormat format;
    std::string_view name;                // the OpenGL spelling: "ALPHA", "LUMINANCE_ALPHA", ...
    int storedChannels;                   // channels kept in the Vulkan image
    std::array<SwizzleSource, 4> swizzle; // RGBA as the shader sees it
};

const BaseFormatInfo& baseFormatInfo(BaseFormat format);
// The channel of an RGBA colour that the base format keeps in its stored channel `storedChannel`: the same
// one, except that a stored channel only the alpha swizzle reads holds alpha (ALPHA's channel 0,
// LUMINANCE_ALPHA's channel 1).
int sourceChannelOf(const BaseFormatInfo& info, int storedChannel);
std::optional<BaseFormat> baseFormatFromName(std::string_view name);

} // namespace texgraph
