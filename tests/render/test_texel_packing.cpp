// Packing an image into 8-bit texels rounds as lround(clamp(value, 0, 1) * 255) does, half away from zero,
// for every value a float image can hold: below 0, above 1, NaN and the infinities included (the packer
// rounds without the library call, so this checks it against the definition).
#include "gpu/texel_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

namespace texgraph {
namespace {

int definition(float value) {
    if (std::isnan(value)) return 0;
    return static_cast<int>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

TEST(TexelPacking, EightBitChannelsRoundAsLroundDoes) {
    std::vector<float> values{0.0f,
                              -0.0f,
                              1.0f,
                              -1.0f,
                              2.0f,
                              std::numeric_limits<float>::quiet_NaN(),
                              std::numeric_limits<float>::infinity(),
                              -std::numeric_limits<float>::infinity()};
    // Every half-code boundary and its neighbours, and a sweep of [0, 1] by bit pattern.
    for (int code = 0; code < 256; ++code)
        for (const float offset : {-1e-7f, 0.0f, 1e-7f})
            values.push_back((static_cast<float>(code) + 0.5f + offset) / 255.0f);
    std::uint32_t one;
    const float unit = 1.0f;
    std::memcpy(&one, &unit, sizeof one);
    for (std::uint32_t bits = 0; bits <= one; bits += 4099) {
        float value;
        std::memcpy(&value, &bits, sizeof value);
        values.push_back(value);
    }
    Image image(static_cast<int>(values.size()), 1, 1, ColorSpace::Linear, Precision::F32);
    image.pixels = values;
    const TexelFormat format{.format = vk::Format::eR8Unorm, .channels = 1, .precision = Precision::U8};
    const std::vector<std::byte> packed =
        packTexels(image, format, {0, kSourceZero, kSourceZero, kSourceOne});
    ASSERT_EQ(packed.size(), values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        ASSERT_EQ(static_cast<int>(packed[i]), definition(values[i])) << "value " << values[i];
}

} // namespace
} // namespace texgraph
