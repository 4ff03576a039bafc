// Image construction, the sRGB transfer functions and quantization to a storage precision.
#include "texgraph/image.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace texgraph {

Image::Image(int width, int height, int channels, ColorSpace colorSpace, Precision precision)
    : width(width), height(height), channels(channels), colorSpace(colorSpace), precision(precision) {
    if (width < 0 || height < 0 || channels < 1 || channels > 4)
        throw std::invalid_argument("Image: width and height must be >= 0 and channels 1..4");
    pixels.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                      static_cast<std::size_t>(channels),
                  0.0f);
}

// Negative inputs (possible in HDR or filtered data) are mirrored rather than fed to pow(), which would give
// NaN.
float srgbToLinear(float encoded) {
    if (encoded < 0.0f) return -srgbToLinear(-encoded);
    if (encoded <= 0.04045f) return encoded / 12.92f;
    return std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float linear) {
    if (linear < 0.0f) return -linearToSrgb(-linear);
    if (linear <= 0.0031308f) return linear * 12.92f;
    return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

namespace {

float quantizeToUnsigned(float value, float maxCode) {
    if (std::isnan(value)) return 0.0f;
    const float clamped = std::clamp(value, 0.0f, 1.0f);
    return std::floor(clamped * maxCode + 0.5f) / maxCode;
}

// Round to the nearest IEEE binary16 value (ties to even), returned as a float. Every half is a multiple of
// its binade's quantum 2^(exponent-10), down to the subnormal quantum 2^-24, so rounding to a multiple of
// that quantum is exact half rounding; scaling by powers of two is exact in float, and nearbyint ties to
// even.
float quantizeToHalf(float value) {
    if (!std::isfinite(value) || value == 0.0f) return value;
    constexpr float largestHalf = 65504.0f;
    int exponent = 0;
    std::frexp(value, &exponent); // |value| = m * 2^exponent, m in [0.5, 1)
    const int quantumExponent = std::max(exponent - 11, -24);
    const float rounded = std::ldexp(std::nearbyint(std::ldexp(value, -quantumExponent)), quantumExponent);
    if (std::fabs(rounded) > largestHalf) return std::copysign(std::numeric_limits<float>::infinity(), value);
    return rounded;
}

} // namespace

void quantizeToPrecision(Image& image) {
    switch (image.precision) {
    case Precision::U8:
        for (float& v : image.pixels)
            v = quantizeToUnsigned(v, 255.0f);
        break;
    case Precision::U16:
        for (float& v : image.pixels)
            v = quantizeToUnsigned(v, 65535.0f);
        break;
    case Precision::F16:
        for (float& v : image.pixels)
            v = quantizeToHalf(v);
        break;
    case Precision::F32:
        break;
    case Precision::S8:
        // SNORM: value = code / 127, codes -127..127 (Vulkan maps -128 to -1 too).
        for (float& v : image.pixels)
            v = std::isnan(v) ? 0.0f : std::round(std::clamp(v, -1.0f, 1.0f) * 127.0f) / 127.0f;
        break;
    }
}

} // namespace texgraph
