// Procedural textures: determinism, exact checker and brick content, and seamless tiling.
#include "texgraph/image.hpp"
#include "texgraph/procedural.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <stdexcept>

using texgraph::ColorSpace;
using texgraph::Image;
using texgraph::Precision;
using texgraph::Rgba;

namespace {

constexpr Rgba white{1.0f, 1.0f, 1.0f, 1.0f};
constexpr Rgba red{200.0f / 255.0f, 10.0f / 255.0f, 20.0f / 255.0f, 1.0f};
constexpr Rgba grey{0.5f, 0.5f, 0.5f, 128.0f / 255.0f}; // 0.5 quantizes to 128/255

void expectPixel(const Image& image, int x, int y, Rgba expected) {
    const float u8 = 255.0f;
    EXPECT_EQ(image.at(x, y, 0), std::round(expected.r * u8) / u8) << "red at " << x << "," << y;
    EXPECT_EQ(image.at(x, y, 1), std::round(expected.g * u8) / u8) << "green at " << x << "," << y;
    EXPECT_EQ(image.at(x, y, 2), std::round(expected.b * u8) / u8) << "blue at " << x << "," << y;
    EXPECT_EQ(image.at(x, y, 3), std::round(expected.a * u8) / u8) << "alpha at " << x << "," << y;
}

void expectSrgbRgba8(const Image& image, int size) {
    EXPECT_EQ(image.width, size);
    EXPECT_EQ(image.height, size);
    EXPECT_EQ(image.channels, 4);
    EXPECT_EQ(image.colorSpace, ColorSpace::Srgb);
    EXPECT_EQ(image.precision, Precision::U8);
    for (float v : image.pixels)
        ASSERT_EQ(v, std::round(v * 255.0f) / 255.0f) << "values are 8-bit codes";
}

double meanAbsoluteColumnDifference(const Image& image, int columnA, int columnB) {
    double sum = 0.0;
    for (int y = 0; y < image.height; ++y)
        sum += std::fabs(image.at(columnA, y, 0) - image.at(columnB, y, 0));
    return sum / image.height;
}

double meanAbsoluteRowDifference(const Image& image, int rowA, int rowB) {
    double sum = 0.0;
    for (int x = 0; x < image.width; ++x)
        sum += std::fabs(image.at(x, rowA, 0) - image.at(x, rowB, 0));
    return sum / image.width;
}

bool sameColumn(const Image& image, int columnA, int columnB) {
    for (int y = 0; y < image.height; ++y)
        for (int c = 0; c < 4; ++c)
            if (image.at(columnA, y, c) != image.at(columnB, y, c)) return false;
    return true;
}

bool sameRow(const Image& image, int rowA, int rowB) {
    for (int x = 0; x < image.width; ++x)
        for (int c = 0; c < 4; ++c)
            if (image.at(x, rowA, c) != image.at(x, rowB, c)) return false;
    return true;
}

} // namespace

TEST(ProceduralChecker, CellsAreExact) {
    const Image checker = texgraph::makeChecker(8, 4, white, red); // cells of 2x2 pixels
    expectSrgbRgba8(checker, 8);
    expectPixel(checker, 0, 0, white);
    expectPixel(checker, 1, 1, white);
    expectPixel(checker, 2, 0, red);
    expectPixel(checker, 0, 2, red);
    expectPixel(checker, 3, 3, white);
    expectPixel(checker, 4, 1, white);
    expectPixel(checker, 7, 0, red);
    expectPixel(checker, 7, 7, white);
}

TEST(ProceduralChecker, QuantizesColoursToU8) {
    const Image checker = texgraph::makeChecker(4, 2, grey, white);
    expectPixel(checker, 0, 0, grey);
    EXPECT_EQ(checker.at(0, 0, 0), 128.0f / 255.0f);
    expectPixel(checker, 2, 0, white);
}

TEST(ProceduralChecker, UnevenCellSizesStillCoverEveryPixel) {
    const Image checker = texgraph::makeChecker(10, 4, white, red); // 2.5 pixels per cell
    expectSrgbRgba8(checker, 10);
    expectPixel(checker, 0, 0, white);
    expectPixel(checker, 9, 9, white); // cell (3,3)
    expectPixel(checker, 9, 0, red);
}

TEST(ProceduralBricks, BrickAndMortarColours) {
    // 8 rows of 32 px, 4 bricks of 64 px per row; mortar straddles each joint.
    const Image bricks = texgraph::makeBricks(256, 8, red, grey);
    expectSrgbRgba8(bricks, 256);
    expectPixel(bricks, 32, 16, red);  // centre of the first brick
    expectPixel(bricks, 32, 0, grey);  // horizontal joint at the top edge
    expectPixel(bricks, 32, 32, grey); // joint between rows 0 and 1
    expectPixel(bricks, 0, 16, grey);  // vertical joint at the left edge in an unshifted row
    expectPixel(bricks, 64, 16, grey);
    expectPixel(bricks, 0, 48, red); // row 1 is shifted by half a brick
    expectPixel(bricks, 32, 48, grey);
}

TEST(ProceduralBricks, TilesSeamlessly) {
    const Image bricks = texgraph::makeBricks(128, 6, red, grey);
    // Mortar lines straddle the edges, so the last column/row mirrors the first one across the seam.
    EXPECT_TRUE(sameColumn(bricks, 0, 127));
    EXPECT_TRUE(sameRow(bricks, 0, 127));
}

TEST(ProceduralNoise, IsDeterministicPerSeed) {
    const Image a = texgraph::makeNoise(64, 4, 1234u);
    const Image b = texgraph::makeNoise(64, 4, 1234u);
    const Image c = texgraph::makeNoise(64, 4, 1235u);
    expectSrgbRgba8(a, 64);
    EXPECT_EQ(a.pixels, b.pixels);
    EXPECT_NE(a.pixels, c.pixels);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        differing += a.pixels[i] != c.pixels[i];
    EXPECT_GT(differing, a.pixels.size() / 2) << "another seed should change most of the image";
}

TEST(ProceduralNoise, IsGreyWithOpaqueAlphaAndVaries) {
    const Image noise = texgraph::makeNoise(64, 3, 7u);
    float lowest = 1.0f, highest = 0.0f;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            EXPECT_EQ(noise.at(x, y, 0), noise.at(x, y, 1));
            EXPECT_EQ(noise.at(x, y, 0), noise.at(x, y, 2));
            EXPECT_EQ(noise.at(x, y, 3), 1.0f);
            lowest = std::min(lowest, noise.at(x, y, 0));
            highest = std::max(highest, noise.at(x, y, 0));
        }
    }
    EXPECT_GT(highest - lowest, 0.2f) << "noise should not be flat";
}

TEST(ProceduralNoise, TilesSeamlessly) {
    constexpr int size = 128;
    const Image noise = texgraph::makeNoise(size, 4, 99u);
    // Across the seam the step is like any step between neighbours; far-apart columns differ much more.
    double largestNeighbourStep = 0.0, largestRowStep = 0.0;
    for (int x = 0; x + 1 < size; ++x)
        largestNeighbourStep = std::max(largestNeighbourStep, meanAbsoluteColumnDifference(noise, x, x + 1));
    for (int y = 0; y + 1 < size; ++y)
        largestRowStep = std::max(largestRowStep, meanAbsoluteRowDifference(noise, y, y + 1));
    const double seamStep = meanAbsoluteColumnDifference(noise, size - 1, 0);
    const double rowSeamStep = meanAbsoluteRowDifference(noise, size - 1, 0);
    EXPECT_LE(seamStep, largestNeighbourStep);
    EXPECT_LE(rowSeamStep, largestRowStep);
    EXPECT_LT(seamStep, 0.05);
    EXPECT_GT(meanAbsoluteColumnDifference(noise, 0, size / 2), 3.0 * seamStep);
}

TEST(Procedural, InvalidSizesAreRejected) {
    EXPECT_THROW(texgraph::makeChecker(0, 2, white, red), std::invalid_argument);
    EXPECT_THROW(texgraph::makeChecker(8, 0, white, red), std::invalid_argument);
    EXPECT_THROW(texgraph::makeBricks(8, 0, white, red), std::invalid_argument);
    EXPECT_THROW(texgraph::makeNoise(8, 0, 1u), std::invalid_argument);
    EXPECT_THROW(texgraph::makeFoliage(0, 8, white, red, 1u), std::invalid_argument);
    EXPECT_THROW(texgraph::makeFoliage(8, 0, white, red, 1u), std::invalid_argument);
}

// A tree: opaque leaves and trunk with antialiased edges, a transparent border (so REPEAT shows no seam),
// the trunk at the foot, leaves in the crown with gaps between them, deterministic per seed.
TEST(ProceduralFoliage, IsATreeWithAntialiasedAlphaAndATransparentBorder) {
    constexpr int size = 128;
    constexpr Rgba leaves{0.2f, 0.6f, 0.2f, 1.0f}, trunk{0.4f, 0.25f, 0.1f, 1.0f};
    const Image tree = texgraph::makeFoliage(size, 8, leaves, trunk, 3u);
    expectSrgbRgba8(tree, size);
    std::size_t opaque = 0, partial = 0, passing = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float alpha = tree.at(x, y, 3);
            opaque += alpha == 1.0f;
            partial += alpha > 0.0f && alpha < 1.0f;
            passing += alpha > 0.5f;
            if (x == 0 || y == 0 || x == size - 1 || y == size - 1) EXPECT_EQ(alpha, 0.0f) << x << "," << y;
        }
    const double coverage = static_cast<double>(passing) / (size * size);
    EXPECT_GT(coverage, 0.15);
    EXPECT_LT(coverage, 0.35);
    EXPECT_GT(opaque, 0u);
    EXPECT_GT(partial, 0u) << "antialiased edges";
    EXPECT_LT(partial, opaque + passing) << "partial alpha only along the edges";
    // The trunk's foot, opaque and in the trunk colour.
    expectPixel(tree, size / 2, size * 9 / 10, trunk);
    // The crown has leaves and gaps: along its middle row both opaque and transparent texels, in runs.
    int transitions = 0;
    for (int x = size / 8; x + 1 < size * 7 / 8; ++x)
        transitions += tree.at(x, size * 2 / 5, 3) != tree.at(x + 1, size * 2 / 5, 3);
    EXPECT_GE(transitions, 4) << "leaf clusters with gaps between them";
    EXPECT_EQ(tree.pixels, texgraph::makeFoliage(size, 8, leaves, trunk, 3u).pixels);
    EXPECT_NE(tree.pixels, texgraph::makeFoliage(size, 8, leaves, trunk, 4u).pixels);
}
