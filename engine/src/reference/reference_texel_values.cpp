// From a stored texel to the value a shader reads: sRGB decoding and the base-format swizzle, in double.
#include "reference/reference_sampling.hpp"

#include <cmath>

namespace texgraph {
namespace {

// The engine's upload puts the source's channels where the base-format table says (sourceChannelOf).
double storedChannel(const BaseFormatInfo& info, int channel, const std::array<double, 4>& rgba) {
    return rgba[static_cast<std::size_t>(sourceChannelOf(info, channel))];
}

double swizzled(const BaseFormatInfo& info, SwizzleSource source, const std::array<double, 4>& rgba) {
    switch (source) {
    case SwizzleSource::Zero:
        return 0.0;
    case SwizzleSource::One:
        return 1.0;
    default:
        return storedChannel(info, static_cast<int>(source) - static_cast<int>(SwizzleSource::Channel0),
                             rgba);
    }
}

} // namespace

double referenceSrgbToLinear(double encoded) {
    if (encoded < 0.0) return -referenceSrgbToLinear(-encoded);
    if (encoded <= 0.04045) return encoded / 12.92;
    return std::pow((encoded + 0.055) / 1.055, 2.4);
}

std::array<double, 4> decodeForShader(std::array<double, 4> stored, ColorSpace colorSpace) {
    if (colorSpace == ColorSpace::Linear) return stored;
    return {referenceSrgbToLinear(stored[0]), referenceSrgbToLinear(stored[1]),
            referenceSrgbToLinear(stored[2]), stored[3]};
}

std::array<double, 4> applyBaseFormat(BaseFormat format, std::array<double, 4> rgba) {
    const BaseFormatInfo& info = baseFormatInfo(format);
    return {swizzled(info, info.swizzle[0], rgba), swizzled(info, info.swizzle[1], rgba),
            swizzled(info, info.swizzle[2], rgba), swizzled(info, info.swizzle[3], rgba)};
}

} // namespace texgraph
