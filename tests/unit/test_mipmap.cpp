// Mip chain sizes and the values of the area-weighted box filter, linear and sRGB.
#include "texgraph/image.hpp"
#include "texgraph/mipmap.hpp"

#include <cmath>
#include <gtest/gtest.h>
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
