// Image construction, the sRGB transfer functions and quantization to a storage precision.
#include "texgraph/image.hpp"

#include "util/huge_pages.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace texgraph {

Image::Image(int width, int height, int channels, ColorSpace colorSpace, Precision precision)
    : width(width), height(height), channels(channels), colorSpace(colorSpace), precision(precision) {
    if (width < 0 || height < 0 || channels < 1 || channels > 4)
        throw std::invalid_argument("Image: width and height must be >= 0 and channels 1..4");
    const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                              static_cast<std::size_t>(channels);
    pixels.reserve(count); // allocated, not yet touched: the zero fill below is the first touch
    adviseHugePages(pixels.data(), count * sizeof(float));
    pixels.resize(count, 0.0f);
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

// The U8 code quantizeToPrecision gives linearToSrgb(linear): the definition the table below reproduces.
int directSrgbCode(float linear) {
    return static_cast<int>(quantizeToUnsigned(linearToSrgb(linear), 255.0f) * 255.0f + 0.5f);
}

std::uint32_t bitsOf(float value) {
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}

float floatOf(std::uint32_t bits) {
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

// pow() dominates building a mip chain of an 8-bit sRGB image (four decodes and one encode per texel of the
// next level), and every such value is one of 256 codes. Decoding is a lookup. Encoding finds the code among
// the 255 least linear values that reach each code, found by bisection over the (ordered) bit patterns of
// non-negative floats with directSrgbCode itself, so the table equals the function wherever that function
// is monotone. pow() is only nearly monotone, and a wobble matters only where it crosses a boundary, i.e.
// near one of these values, so each is checked against directSrgbCode over the 256 floats around it; if a
// check fails the table is not used and every encode calls directSrgbCode.
struct SrgbU8Tables {
    std::array<float, 256> linear{};
    std::array<float, 255>
        leastForCode{}; // [k - 1]: the least linear value in [0, 1] whose code is k or more
    bool encodeByTable = true;

    SrgbU8Tables() {
        for (int code = 0; code < 256; ++code)
            linear[static_cast<std::size_t>(code)] = srgbToLinear(static_cast<float>(code) / 255.0f);
        for (int code = 1; code < 256; ++code) {
            std::uint32_t below = bitsOf(0.0f), atOrAbove = bitsOf(1.0f); // code(0) = 0, code(1) = 255
            while (atOrAbove - below > 1) {
                const std::uint32_t middle = below + (atOrAbove - below) / 2;
                (directSrgbCode(floatOf(middle)) >= code ? atOrAbove : below) = middle;
            }
            leastForCode[static_cast<std::size_t>(code - 1)] = floatOf(atOrAbove);
        }
        // Per bucket of float bit patterns (the top 16 bits: sign, exponent and 7 mantissa bits), the code of
        // the bucket's least value; a value's code is that or a step or two above it (a bucket spans under
        // one percent of its values, less than one code's width at every code).
        for (std::uint32_t bucket = 0; bucket < kBuckets; ++bucket)
            bucketCode[bucket] = static_cast<std::uint8_t>(codeBySearch(floatOf(bucket << 16)));
        for (const float least : leastForCode)
            for (std::int64_t step = -128; step < 128 && encodeByTable; ++step) {
                const std::int64_t bits = static_cast<std::int64_t>(bitsOf(least)) + step;
                if (bits < 0 || bits > static_cast<std::int64_t>(bitsOf(1.0f))) continue;
                const float value = floatOf(static_cast<std::uint32_t>(bits));
                encodeByTable = codeByTable(value) == directSrgbCode(value);
            }
    }
    static constexpr std::uint32_t kBuckets = (0x3F800000u >> 16) + 1; // the non-negative floats up to 1
    std::array<std::uint8_t, kBuckets> bucketCode{};

    int codeBySearch(float value) const {
        return static_cast<int>(std::upper_bound(leastForCode.begin(), leastForCode.end(), value) -
                                leastForCode.begin());
    }
    // For a value in [0, 1] (-0 included: the sign bit is dropped): the search's answer, from the value's
    // bucket upwards.
    int codeByTable(float value) const {
        int code = bucketCode[(bitsOf(value) & 0x7FFFFFFFu) >> 16];
        while (code < 255 && value >= leastForCode[static_cast<std::size_t>(code)])
            ++code;
        return code;
    }
};

const SrgbU8Tables& srgbU8Tables() {
    static const SrgbU8Tables tables; // constant after construction, which C++ makes thread-safe
    return tables;
}

} // namespace

float srgbCodeToLinear(int code) {
    if (code < 0 || code > 255) throw std::invalid_argument("srgbCodeToLinear: the code must be 0..255");
    return srgbU8Tables().linear[static_cast<std::size_t>(code)];
}

int linearToSrgbCode(float linear) {
    const SrgbU8Tables& tables = srgbU8Tables();
    if (!tables.encodeByTable || !(linear >= 0.0f && linear <= 1.0f)) return directSrgbCode(linear);
    return tables.codeByTable(linear);
}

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
