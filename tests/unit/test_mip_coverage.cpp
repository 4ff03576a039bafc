// Alpha-test coverage per mip level: how it is counted (8-bit steps, GREATER the cutoff, as the alpha test
// compares), that plain box-filtered mips of foliage lose it with distance, and that coverage-preserving mips
// keep level 0's coverage while leaving colour alone.
#include "texgraph/mipmap.hpp"
#include "texgraph/procedural.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <iostream>
#include <stdexcept>

namespace texgraph {
namespace {

Image alphaImage(int width, int height, const std::vector<float>& alphas) {
    Image image(width, height, 2, ColorSpace::Linear, Precision::U8);
    for (int i = 0; i < width * height; ++i) {
        image.pixels[static_cast<std::size_t>(2 * i)] =
            128.0f / 255.0f; // an 8-bit value: quantizing keeps it
        image.pixels[static_cast<std::size_t>(2 * i + 1)] = alphas[static_cast<std::size_t>(i)];
    }
    return image;
}

// The tree texgraph-alphatest draws.
Image tree() {
    return makeFoliage(128, 8, {0.25f, 0.55f, 0.2f, 1.0f}, {0.4f, 0.26f, 0.13f, 1.0f}, 3);
}

constexpr MipOptions kPreserve{.alpha = MipAlpha::PreserveCoverage, .coverageCutoff = 0.5f};

TEST(AlphaCoverage, CountsTexelsAboveTheCutoffIn8BitSteps) {
    // The cutoff 0.5 is 128/255 in 8-bit steps (127.5 rounds up): 128/255 does not pass, 129/255 does.
    const Image image = alphaImage(2, 2, {128.0f / 255.0f, 129.0f / 255.0f, 1.0f, 0.0f});
    EXPECT_DOUBLE_EQ(alphaCoverage(image, 0.5f), 0.5);
    EXPECT_DOUBLE_EQ(alphaCoverage(image, 0.0f), 0.75);
    EXPECT_DOUBLE_EQ(alphaCoverage(image, 1.0f), 0.0);
}

TEST(AlphaCoverage, NeedsAnAlphaChannel) {
    const Image rgb(4, 4, 3, ColorSpace::Srgb, Precision::U8);
    EXPECT_THROW(alphaCoverage(rgb, 0.5f), std::invalid_argument);
    EXPECT_THROW(generateMipChain(rgb, kPreserve), std::invalid_argument);
    EXPECT_NO_THROW(generateMipChain(rgb)); // plain mips need no alpha
    const Image withAlpha = alphaImage(2, 2, {0, 0, 1, 1});
    EXPECT_THROW(generateMipChain(withAlpha, {.alpha = MipAlpha::PreserveCoverage, .coverageCutoff = 1.5f}),
                 std::invalid_argument);
}

TEST(AlphaCoverage, ScaleReachesTheTargetOnARamp) {
    // 256 distinct alphas 0..255/255: any multiple of 1/256 is reachable exactly.
    std::vector<float> ramp(256);
    for (int i = 0; i < 256; ++i)
        ramp[static_cast<std::size_t>(i)] = static_cast<float>(i) / 255.0f;
    const Image image = alphaImage(16, 16, ramp);
    ASSERT_DOUBLE_EQ(alphaCoverage(image, 0.5f), 127.0 / 256.0);
    for (const double target : {0.125, 0.25, 0.75, 0.9375}) {
        const Image scaled = scaleAlphaToCoverage(image, 0.5f, target);
        EXPECT_DOUBLE_EQ(alphaCoverage(scaled, 0.5f), target) << "target " << target;
        for (std::size_t i = 0; i < scaled.pixels.size(); i += 2)
            ASSERT_EQ(scaled.pixels[i], image.pixels[i]) << "colour is unchanged";
        for (std::size_t i = 1; i < scaled.pixels.size(); i += 2)
            ASSERT_EQ(scaled.pixels[i], std::round(scaled.pixels[i] * 255.0f) / 255.0f) << "quantized";
    }
}

TEST(AlphaCoverage, PlainMipsOfFoliageLoseCoveragePreservingMipsKeepIt) {
    const Image base = tree();
    const auto plain = generateMipChain(base);
    const auto preserving = generateMipChain(base, kPreserve);
    ASSERT_EQ(plain.size(), 8u);
    ASSERT_EQ(preserving.size(), plain.size());
    const auto plainCoverage = alphaCoveragePerLevel(plain, 0.5f);
    const auto preservingCoverage = alphaCoveragePerLevel(preserving, 0.5f);
    std::cout << "level  size  plain  preserving\n";
    for (std::size_t level = 0; level < plain.size(); ++level)
        std::cout << level << "  " << plain[level].width << "  " << plainCoverage[level] << "  "
                  << preservingCoverage[level] << "\n";
    const double level0 = plainCoverage[0];
    EXPECT_GT(level0, 0.15);
    EXPECT_LT(level0, 0.35);
    EXPECT_EQ(preservingCoverage[0], level0);
    // Plain: the tree thins out level by level (its leaves are about two texels wide), to under 85 % of its
    // coverage at 16 x 16 and under half at 4 x 4.
    for (std::size_t level = 1; level <= 5; ++level)
        EXPECT_LT(plainCoverage[level], plainCoverage[level - 1]) << "level " << level;
    EXPECT_LT(plainCoverage[3], 0.85 * level0);
    EXPECT_LT(plainCoverage[5], 0.5 * level0);
    // Preserving: within half a percentage point while a level has 256 texels or more (16 x 16), within one
    // texel's share below that.
    for (std::size_t level = 1; level < preserving.size(); ++level) {
        const double texels = preserving[level].width * preserving[level].height;
        const double bound = texels >= 256 ? 0.005 : std::max(0.005, 1.0 / texels);
        EXPECT_NEAR(preservingCoverage[level], level0, bound) << "level " << level;
    }
    // Only alpha changes: colour channels are exactly the plain ones.
    for (std::size_t level = 0; level < plain.size(); ++level)
        for (std::size_t i = 0; i < plain[level].pixels.size(); ++i)
            if (i % 4 != 3)
                ASSERT_EQ(preserving[level].pixels[i], plain[level].pixels[i]) << "level " << level;
}

TEST(AlphaCoverage, ALevelAlreadyAtTheTargetIsUnchanged) {
    const Image image = alphaImage(2, 2, {0.0f, 1.0f, 0.2f, 0.8f});
    const Image scaled = scaleAlphaToCoverage(image, 0.5f, 0.5);
    EXPECT_EQ(scaled.pixels, image.pixels);
}

TEST(MipAlphaNames, RoundTrip) {
    for (MipAlpha alpha : allMipAlphas())
        EXPECT_EQ(mipAlphaFromName(mipAlphaName(alpha)), alpha);
    EXPECT_EQ(mipAlphaName(MipAlpha::PreserveCoverage), "PRESERVE_COVERAGE");
    EXPECT_FALSE(mipAlphaFromName("preserve_coverage").has_value());
}

} // namespace
} // namespace texgraph
