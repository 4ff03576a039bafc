// The mip-level selection of the CPU sampling reference, its level of detail, sRGB decoding and base-format
// swizzle, checked against values worked out by hand from the Vulkan specification and the reference page.
#include "reference/reference_sampling.hpp"
#include "texgraph/error.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

namespace texgraph {
namespace {

Image constantLevel(int width, int height, std::array<float, 4> rgba) {
    Image image(width, height, 4, ColorSpace::Linear, Precision::F32);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 4; ++c)
                image.at(x, y, c) = rgba[static_cast<std::size_t>(c)];
    return image;
}

// Three levels whose red channel says which level was read: 0.125, 0.25, 0.5.
std::vector<Image> threeLevelChain() {
    return {constantLevel(4, 4, {0.125f, 0, 0, 1}), constantLevel(2, 2, {0.25f, 0, 0, 1}),
            constantLevel(1, 1, {0.5f, 0, 0, 1})};
}

SamplerDesc withMipMode(MipMode mode) {
    SamplerDesc sampler = SamplerDesc::trilinear(Wrap::ClampToEdge);
    sampler.mipMode = mode;
    return sampler;
}

double redAtLod(const SamplerDesc& sampler, double lod) {
    return sampleReferenceMip(threeLevelChain(), sampler, 0.5, 0.5, lod)[0];
}

TEST(ReferenceMip, NoneStaysOnLevelZeroWhateverTheLodRange) {
    SamplerDesc sampler = withMipMode(MipMode::None);
    EXPECT_DOUBLE_EQ(redAtLod(sampler, 1.7), 0.125);
    sampler.minLod = 2.0f; // ignored: the engine's samplers clamp NONE to level 0
    EXPECT_DOUBLE_EQ(redAtLod(sampler, 1.7), 0.125);
}

TEST(ReferenceMip, NearestRoundsToTheNearestLevelHalvesDown) {
    const SamplerDesc sampler = withMipMode(MipMode::Nearest);
    EXPECT_DOUBLE_EQ(redAtLod(sampler, 0.25), 0.125);
    EXPECT_DOUBLE_EQ(redAtLod(sampler, 0.5), 0.125); // ceil(0.5 + 0.5) - 1 = 0
    EXPECT_DOUBLE_EQ(redAtLod(sampler, 0.75), 0.25);
    EXPECT_DOUBLE_EQ(redAtLod(sampler, 1.5), 0.25);
    EXPECT_DOUBLE_EQ(redAtLod(sampler, 1.75), 0.5);
    EXPECT_DOUBLE_EQ(redAtLod(sampler, 9.0), 0.5); // clamped to the last level
}

TEST(ReferenceMip, LinearBlendsTheTwoNearestLevels) {
    const SamplerDesc sampler = withMipMode(MipMode::Linear);
    EXPECT_DOUBLE_EQ(redAtLod(sampler, 0.25), 0.75 * 0.125 + 0.25 * 0.25);
    EXPECT_DOUBLE_EQ(redAtLod(sampler, 1.5), 0.375);
    EXPECT_DOUBLE_EQ(redAtLod(sampler, 2.0), 0.5);
    EXPECT_DOUBLE_EQ(redAtLod(sampler, 7.0), 0.5);
}

TEST(ReferenceMip, TrilinearHalfwayBetweenTwoConstantColours) {
    const std::vector<Image> redThenBlue{constantLevel(2, 2, {1, 0, 0, 1}),
                                         constantLevel(1, 1, {0, 0, 1, 0})};
    const auto value = sampleReferenceMip(redThenBlue, SamplerDesc::trilinear(), 0.3, 0.8, 0.5);
    EXPECT_DOUBLE_EQ(value[0], 0.5);
    EXPECT_DOUBLE_EQ(value[1], 0.0);
    EXPECT_DOUBLE_EQ(value[2], 0.5);
    EXPECT_DOUBLE_EQ(value[3], 0.5);
}

TEST(ReferenceMip, LodBiasShiftsTheLevel) {
    SamplerDesc sampler = withMipMode(MipMode::Nearest);
    sampler.lodBias = 1.0f;
    EXPECT_DOUBLE_EQ(redAtLod(sampler, 0.0), 0.25);
    sampler.lodBias = -5.0f;
    EXPECT_DOUBLE_EQ(redAtLod(sampler, 2.0), 0.125);
}

TEST(ReferenceMip, MinLodAndMaxLodClampTheLevel) {
    SamplerDesc sampler = withMipMode(MipMode::Nearest);
    sampler.minLod = 1.0f;
    EXPECT_DOUBLE_EQ(redAtLod(sampler, -3.0), 0.25); // a magnifying lod is lifted to level 1
    sampler.minLod = 0.0f;
    sampler.maxLod = 1.0f;
    EXPECT_DOUBLE_EQ(redAtLod(sampler, 5.0), 0.25);
    SamplerDesc linear = withMipMode(MipMode::Linear);
    linear.maxLod = 0.5f;
    EXPECT_DOUBLE_EQ(redAtLod(linear, 3.0), (0.125 + 0.25) / 2);
}

TEST(ReferenceMip, MagFilterAtLodZeroMinFilterAboveIt) {
    // One 2x1 level, texels 0 and 1; at u = 0.5 NEAREST reads texel 1 and LINEAR blends to 0.5.
    Image ramp(2, 1, 1, ColorSpace::Linear, Precision::F32);
    ramp.at(0, 0, 0) = 0.0f;
    ramp.at(1, 0, 0) = 1.0f;
    const std::vector<Image> single{ramp};
    SamplerDesc sampler = SamplerDesc::trilinear(Wrap::ClampToEdge);
    sampler.magFilter = Filter::Nearest;
    sampler.minFilter = Filter::Linear;
    EXPECT_DOUBLE_EQ(sampleReferenceMip(single, sampler, 0.5, 0.5, -2.0)[0], 1.0);
    EXPECT_DOUBLE_EQ(sampleReferenceMip(single, sampler, 0.5, 0.5, 0.0)[0], 1.0); // lod 0 magnifies
    EXPECT_DOUBLE_EQ(sampleReferenceMip(single, sampler, 0.5, 0.5, 0.01)[0], 0.5);
    EXPECT_DOUBLE_EQ(sampleReferenceMip(single, sampler, 0.5, 0.5, 3.0)[0], 0.5); // clamped to the one level
    sampler.magFilter = Filter::Linear;
    sampler.minFilter = Filter::Nearest;
    EXPECT_DOUBLE_EQ(sampleReferenceMip(single, sampler, 0.5, 0.5, 0.0)[0], 0.5);
    EXPECT_DOUBLE_EQ(sampleReferenceMip(single, sampler, 0.5, 0.5, 1.0)[0], 1.0);
    // With MipMode::None a minLod above zero does not turn magnification into minification.
    sampler.mipMode = MipMode::None;
    sampler.minLod = 2.0f;
    EXPECT_DOUBLE_EQ(sampleReferenceMip(single, sampler, 0.5, 0.5, -1.0)[0], 0.5);
    EXPECT_DOUBLE_EQ(sampleReferenceMip(single, sampler, 0.5, 0.5, 1.0)[0], 1.0);
}

TEST(ReferenceMip, EachLevelIsAddressedAtItsOwnSize) {
    // Level 0 is 4x1 (0, 0, 1, 1), level 1 is 2x1 (0.25, 0.75): u = 0.3 is texel 1 of level 0, texel 0 of
    // level 1.
    Image level0(4, 1, 1, ColorSpace::Linear, Precision::F32),
        level1(2, 1, 1, ColorSpace::Linear, Precision::F32);
    level0.pixels = {0.0f, 0.0f, 1.0f, 1.0f};
    level1.pixels = {0.25f, 0.75f};
    const std::vector<Image> chain{level0, level1};
    const SamplerDesc sampler = SamplerDesc::nearest(Wrap::Repeat);
    SamplerDesc mipped = sampler;
    mipped.mipMode = MipMode::Nearest;
    EXPECT_DOUBLE_EQ(sampleReferenceMip(chain, mipped, 0.3, 0.5, 0.0)[0], 0.0);
    EXPECT_DOUBLE_EQ(sampleReferenceMip(chain, mipped, 0.3, 0.5, 1.0)[0], 0.25);
    EXPECT_DOUBLE_EQ(sampleReferenceMip(chain, mipped, 0.8, 0.5, 1.0)[0], 0.75);
}

TEST(ReferenceMip, EmptyChainAndInvertedLodRangeThrow) {
    EXPECT_THROW(sampleReferenceMip({}, SamplerDesc::trilinear(), 0.5, 0.5, 0.0), Error);
    SamplerDesc inverted = SamplerDesc::trilinear();
    inverted.minLod = 3.0f;
    inverted.maxLod = 1.0f;
    EXPECT_THROW(redAtLod(inverted, 0.0), Error);
}

TEST(ReferenceLod, TwoTimesMinificationIsLevelOne) {
    EXPECT_DOUBLE_EQ(referenceLod(2.0 / 64, 0.0, 0.0, 2.0 / 64, 64, 64), 1.0);
    EXPECT_DOUBLE_EQ(referenceLod(0.5 / 64, 0.0, 0.0, 0.5 / 64, 64, 64), -1.0); // magnification
}

TEST(ReferenceLod, TheLongerDerivativeWinsWithoutAnisotropy) {
    EXPECT_DOUBLE_EQ(referenceLod(4.0 / 64, 0.0, 0.0, 1.0 / 64, 64, 64), 2.0);
    EXPECT_DOUBLE_EQ(referenceLod(0.0, 1.0 / 64, 8.0 / 64, 0.0, 64, 64), 3.0);
    EXPECT_DOUBLE_EQ(referenceLod(3.0 / 64, 4.0 / 64, 0.0, 0.0, 64, 64), std::log2(5.0)); // a 3-4-5 diagonal
}

TEST(ReferenceLod, DerivativesAreMeasuredInTexelsOfEachAxis) {
    // 64x16: one pixel moves 1 texel in u along x and 2 texels in v along y.
    EXPECT_DOUBLE_EQ(referenceLod(1.0 / 64, 0.0, 0.0, 2.0 / 16, 64, 16), 1.0);
}

TEST(ReferenceTexelValues, SrgbDecodesColourButNotAlpha) {
    const auto decoded = decodeForShader({0.5, 0.04, 1.0, 0.5}, ColorSpace::Srgb);
    EXPECT_NEAR(decoded[0], 0.21404114048223255, 1e-15); // ((0.5 + 0.055) / 1.055)^2.4
    EXPECT_NEAR(decoded[1], 0.04 / 12.92, 1e-15);        // the linear segment
    EXPECT_DOUBLE_EQ(decoded[2], 1.0);
    EXPECT_DOUBLE_EQ(decoded[3], 0.5);
    EXPECT_NEAR(referenceSrgbToLinear(0.75), 0.5225215539683921, 1e-15);
    EXPECT_NEAR(referenceSrgbToLinear(-0.5), -0.21404114048223255, 1e-15);
}

TEST(ReferenceTexelValues, LinearIsStoredAsIs) {
    const std::array<double, 4> stored{0.5, 0.04, 1.0, 0.5};
    EXPECT_EQ(decodeForShader(stored, ColorSpace::Linear), stored);
}

TEST(ReferenceTexelValues, BaseFormatGivesTheFixedFunctionCsAs) {
    const std::array<double, 4> rgba{0.1, 0.2, 0.3, 0.4};
    using A = std::array<double, 4>;
    EXPECT_EQ(applyBaseFormat(BaseFormat::Alpha, rgba), (A{0.0, 0.0, 0.0, 0.4}));
    EXPECT_EQ(applyBaseFormat(BaseFormat::Luminance, rgba), (A{0.1, 0.1, 0.1, 1.0}));
    EXPECT_EQ(applyBaseFormat(BaseFormat::LuminanceAlpha, rgba), (A{0.1, 0.1, 0.1, 0.4}));
    EXPECT_EQ(applyBaseFormat(BaseFormat::Intensity, rgba), (A{0.1, 0.1, 0.1, 0.1}));
    EXPECT_EQ(applyBaseFormat(BaseFormat::Rgb, rgba), (A{0.1, 0.2, 0.3, 1.0}));
    EXPECT_EQ(applyBaseFormat(BaseFormat::Rgba, rgba), rgba);
}

} // namespace
} // namespace texgraph
