// Mip chain sizes and the values of the area-weighted box filter, linear and sRGB.
#include "texgraph/image.hpp"
#include "texgraph/mipmap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

using texgraph::ColorSpace;
using texgraph::Image;
using texgraph::Precision;

namespace {

Image imageWithValues(int width, int height, int channels, ColorSpace colorSpace, Precision precision,
                      std::vector<float> values) {
    Image image(width, height, channels, colorSpace, precision);
    image.pixels = std::move(values);
    return image;
}

} // namespace

TEST(MipLevelCount, FullChains) {
    EXPECT_EQ(texgraph::fullMipLevelCount(1, 1), 1);
    EXPECT_EQ(texgraph::fullMipLevelCount(2, 1), 2);
    EXPECT_EQ(texgraph::fullMipLevelCount(256, 256), 9);
    EXPECT_EQ(texgraph::fullMipLevelCount(255, 256), 9);
    EXPECT_EQ(texgraph::fullMipLevelCount(257, 3), 9);
    EXPECT_EQ(texgraph::fullMipLevelCount(640, 480), 10);
    EXPECT_EQ(texgraph::fullMipLevelCount(1, 1024), 11);
}

TEST(MipChain, LevelZeroIsACopyOfTheBase) {
    const Image base =
        imageWithValues(2, 2, 1, ColorSpace::Linear, Precision::F32, {0.1f, 0.2f, 0.3f, 0.45f});
    const auto chain = texgraph::generateMipChain(base);
    ASSERT_EQ(chain.size(), 2u);
    EXPECT_EQ(chain[0].pixels, base.pixels);
    EXPECT_EQ(chain[0].width, 2);
    EXPECT_EQ(chain[1].width, 1);
    EXPECT_EQ(chain[1].height, 1);
}

TEST(MipChain, LinearTwoByTwoAveragesExactly) {
    const Image base = imageWithValues(2, 2, 2, ColorSpace::Linear, Precision::F32,
                                       {0.0f, 1.0f, 0.25f, 0.5f, 0.5f, 0.25f, 0.75f, 0.0f});
    const auto chain = texgraph::generateMipChain(base);
    ASSERT_EQ(chain.size(), 2u);
    ASSERT_EQ(chain[1].pixels.size(), 2u);
    EXPECT_EQ(chain[1].pixels[0], 0.375f);
    EXPECT_EQ(chain[1].pixels[1], 0.4375f);
}

TEST(MipChain, SrgbIsAveragedInLinearLight) {
    // Black and white texels, four channels, alpha 0 and 1: colour averages to 50 % linear grey, which
    // encodes to 188/255 (naive averaging of the codes would give 128); alpha averages linearly to 0.5 (128
    // in U8).
    const Image base = imageWithValues(2, 2, 4, ColorSpace::Srgb, Precision::U8,
                                       {0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0});
    const auto chain = texgraph::generateMipChain(base);
    ASSERT_EQ(chain.size(), 2u);
    const Image& top = chain[1];
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(std::lround(top.at(0, 0, c) * 255.0f), 188) << "channel " << c;
        EXPECT_EQ(top.at(0, 0, c), 188.0f / 255.0f) << "quantized to U8, channel " << c;
    }
    EXPECT_EQ(top.at(0, 0, 3), 128.0f / 255.0f);
    EXPECT_NEAR(texgraph::linearToSrgb(0.5f) * 255.0f, 188.0f, 0.5f);
}

TEST(MipChain, SrgbGreyAlphaKeepsAlphaLinear) {
    const Image base = imageWithValues(2, 1, 2, ColorSpace::Srgb, Precision::U8, {0.0f, 1.0f, 1.0f, 0.0f});
    const auto chain = texgraph::generateMipChain(base);
    ASSERT_EQ(chain.size(), 2u);
    EXPECT_EQ(chain[1].at(0, 0, 0), 188.0f / 255.0f);
    EXPECT_EQ(chain[1].at(0, 0, 1), 128.0f / 255.0f);
}

TEST(MipChain, LinearImagesAreNotDecoded) {
    const Image base = imageWithValues(2, 1, 3, ColorSpace::Linear, Precision::U8, {0, 0, 0, 1, 1, 1});
    const auto chain = texgraph::generateMipChain(base);
    EXPECT_EQ(chain[1].pixels, (std::vector<float>{128.0f / 255.0f, 128.0f / 255.0f, 128.0f / 255.0f}));
}

TEST(MipChain, OddSizeIsAreaWeighted) {
    // 3x3 -> 1x1: every texel covers the same area, so the result is the plain mean.
    const std::vector<float> values{1, 2, 3, 4, 5, 6, 7, 8, 30};
    const auto chain =
        texgraph::generateMipChain(imageWithValues(3, 3, 1, ColorSpace::Linear, Precision::F32, values));
    ASSERT_EQ(chain.size(), 2u);
    EXPECT_FLOAT_EQ(chain[1].pixels[0], 66.0f / 9.0f);

    // 5x1 -> 2x1: each destination texel covers 2.5 source texels, the middle one shared half and half.
    const auto row = texgraph::generateMipChain(
        imageWithValues(5, 1, 1, ColorSpace::Linear, Precision::F32, {1, 2, 4, 8, 16}));
    ASSERT_EQ(row[1].width, 2);
    EXPECT_FLOAT_EQ(row[1].pixels[0], (1 + 2 + 0.5f * 4) / 2.5f);
    EXPECT_FLOAT_EQ(row[1].pixels[1], (0.5f * 4 + 8 + 16) / 2.5f);
}

TEST(MipChain, FiveByThreeChainSizes) {
    const auto chain = texgraph::generateMipChain(Image(5, 3, 4, ColorSpace::Srgb, Precision::U8));
    ASSERT_EQ(chain.size(), 3u);
    EXPECT_EQ(chain[0].width, 5);
    EXPECT_EQ(chain[0].height, 3);
    EXPECT_EQ(chain[1].width, 2);
    EXPECT_EQ(chain[1].height, 1);
    EXPECT_EQ(chain[2].width, 1);
    EXPECT_EQ(chain[2].height, 1);
    for (const Image& level : chain) {
        EXPECT_EQ(level.channels, 4);
        EXPECT_EQ(level.colorSpace, ColorSpace::Srgb);
        EXPECT_EQ(level.precision, Precision::U8);
        EXPECT_EQ(level.pixels.size(), static_cast<std::size_t>(level.width * level.height * 4));
    }
}

TEST(MipChain, ChainLengthMatchesLevelCount) {
    const auto chain = texgraph::generateMipChain(Image(640, 480, 1, ColorSpace::Linear, Precision::U8));
    EXPECT_EQ(chain.size(), static_cast<std::size_t>(texgraph::fullMipLevelCount(640, 480)));
    EXPECT_EQ(chain.back().width, 1);
    EXPECT_EQ(chain.back().height, 1);
}

TEST(MipChain, EveryLevelIsQuantizedToTheBasePrecision) {
    const Image base = imageWithValues(2, 2, 1, ColorSpace::Linear, Precision::U16,
                                       {0.0f, 0.0f, 0.0f, 1.0f / 65535.0f * 3.0f});
    const auto chain = texgraph::generateMipChain(base);
    EXPECT_EQ(chain[1].precision, Precision::U16);
    EXPECT_EQ(chain[1].pixels[0], 1.0f / 65535.0f); // 0.75 of a code rounds to one code

    const Image half =
        imageWithValues(2, 1, 1, ColorSpace::Linear, Precision::F16, {1.0f, 1.0f + 1.0f / 1024.0f});
    EXPECT_EQ(texgraph::generateMipChain(half)[1].pixels[0], 1.0f); // the mean 1 + 2^-11 is a tie, to even
}

TEST(MipChain, ConstantImageStaysConstantAtEveryLevel) {
    Image base(37, 21, 4, ColorSpace::Srgb, Precision::U8);
    for (std::size_t i = 0; i < base.pixels.size(); ++i)
        base.pixels[i] = (i % 4 == 3) ? 1.0f : 77.0f / 255.0f;
    for (const Image& level : texgraph::generateMipChain(base))
        for (std::size_t i = 0; i < level.pixels.size(); ++i)
            ASSERT_EQ(level.pixels[i], base.pixels[i % 4]) << level.width << "x" << level.height;
}

TEST(MipChain, MalformedBaseIsRejected) {
    EXPECT_THROW(texgraph::generateMipChain(Image{}), std::invalid_argument);
    Image wrongSize(2, 2, 1, ColorSpace::Linear, Precision::U8);
    wrongSize.pixels.pop_back();
    EXPECT_THROW(texgraph::generateMipChain(wrongSize), std::invalid_argument);
}

// The 8-bit sRGB tables the chain uses are the transfer functions themselves: every code decodes to
// srgbToLinear(code / 255) bit for bit, and encoding gives round(255 * linearToSrgb(v)) for every linear
// value tried (a sweep of float bit patterns over [0, 1], the values on either side of each code's boundary,
// and what lies outside [0, 1]).
TEST(SrgbCodes, TablesAreTheTransferFunctions) {
    const auto direct = [](float linear) {
        const float encoded = texgraph::linearToSrgb(linear);
        if (std::isnan(encoded)) return 0;
        return static_cast<int>(std::floor(std::clamp(encoded, 0.0f, 1.0f) * 255.0f + 0.5f));
    };
    for (int code = 0; code < 256; ++code)
        ASSERT_EQ(texgraph::srgbCodeToLinear(code), texgraph::srgbToLinear(static_cast<float>(code) / 255.0f))
            << code;
    EXPECT_THROW(texgraph::srgbCodeToLinear(256), std::invalid_argument);
    const auto bitsOf = [](float v) {
        std::uint32_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        return bits;
    };
    const auto floatOf = [](std::uint32_t bits) {
        float v;
        std::memcpy(&v, &bits, sizeof v);
        return v;
    };
    for (std::uint32_t bits = 0; bits <= bitsOf(1.0f); bits += 101)
        ASSERT_EQ(texgraph::linearToSrgbCode(floatOf(bits)), direct(floatOf(bits))) << floatOf(bits);
    for (int code = 1; code < 256; ++code) {
        const float boundary = texgraph::srgbToLinear((code - 0.5f) / 255.0f);
        for (int step = -300; step <= 300; ++step) {
            const float v = floatOf(static_cast<std::uint32_t>(static_cast<int>(bitsOf(boundary)) + step));
            ASSERT_EQ(texgraph::linearToSrgbCode(v), direct(v)) << "near code " << code << ": " << v;
        }
    }
    // The encode table starts from the code of each bucket of 2^16 bit patterns: around every bucket's start.
    for (std::uint32_t bucket = 0; bucket <= (bitsOf(1.0f) >> 16); ++bucket)
        for (std::uint32_t bits = bucket << 16; bits < (bucket << 16) + 3 && bits <= bitsOf(1.0f); ++bits) {
            ASSERT_EQ(texgraph::linearToSrgbCode(floatOf(bits)), direct(floatOf(bits))) << floatOf(bits);
            if (bits > 0)
                ASSERT_EQ(texgraph::linearToSrgbCode(floatOf(bits - 1)), direct(floatOf(bits - 1)))
                    << floatOf(bits - 1);
        }
    for (const float outside :
         {-0.0f, -1.0f, -1e-30f, 1.0000001f, 7.0f, std::numeric_limits<float>::infinity(),
          std::numeric_limits<float>::quiet_NaN()})
        EXPECT_EQ(texgraph::linearToSrgbCode(outside), direct(outside)) << outside;
}

// The chain of an 8-bit sRGB image with even sizes (the fast path: 2x2 blocks, table decode and encode) holds
// exactly what the filter's definition gives: each texel the double-precision mean of its four decoded
// source texels, summed in order, re-encoded and quantized; alpha averaged as it is. Noise, so that every
// code and many boundaries occur.
TEST(MipChain, EvenSrgbLevelsAreTheDefinitionBitForBit) {
    Image base(64, 32, 4, ColorSpace::Srgb, Precision::U8);
    std::uint32_t state = 12345;
    for (float& v : base.pixels) {
        state = state * 1664525u + 1013904223u;
        v = static_cast<float>(state >> 24) / 255.0f;
    }
    const auto chain = texgraph::generateMipChain(base);
    const auto below = texgraph::generateMipLevelsBelow(base);
    ASSERT_EQ(below.size() + 1, chain.size());
    for (std::size_t level = 1; level < chain.size(); ++level) {
        const Image& source = chain[level - 1];
        const Image& made = chain[level];
        EXPECT_EQ(made.pixels, below[level - 1].pixels) << "level " << level;
        if (source.width % 2 != 0 || source.height % 2 != 0) continue; // the general filter's case
        for (int y = 0; y < made.height; ++y)
            for (int x = 0; x < made.width; ++x)
                for (int c = 0; c < 4; ++c) {
                    double sum = 0.0;
                    for (const auto [dx, dy] : {std::pair{0, 0}, {1, 0}, {0, 1}, {1, 1}}) {
                        const float encoded = source.at(2 * x + dx, 2 * y + dy, c);
                        sum += 0.25 * (c == 3 ? encoded : texgraph::srgbToLinear(encoded));
                    }
                    const float mean = static_cast<float>(sum);
                    const float stored = c == 3 ? mean : texgraph::linearToSrgb(mean);
                    const float expected =
                        std::floor(std::clamp(stored, 0.0f, 1.0f) * 255.0f + 0.5f) / 255.0f;
                    ASSERT_EQ(made.at(x, y, c), expected)
                        << "level " << level << " (" << x << ", " << y << ") c" << c;
                }
    }
}
