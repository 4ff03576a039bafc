// The CPU sampling reference, checked against values worked out by hand from the Vulkan specification.
#include "reference/reference_sampling.hpp"

#include <gtest/gtest.h>

namespace texgraph {
namespace {

TEST(ReferenceWrap, RepeatDropsTheIntegerPart) {
    EXPECT_EQ(*wrapTexelIndex(Wrap::Repeat, -1, 4), 3);
    EXPECT_EQ(*wrapTexelIndex(Wrap::Repeat, 4, 4), 0);
    EXPECT_EQ(*wrapTexelIndex(Wrap::Repeat, -9, 4), 3);
    EXPECT_EQ(*wrapTexelIndex(Wrap::Repeat, 1LL << 40, 4), 0); // huge coordinates stay in range
}

TEST(ReferenceWrap, MirroredRepeatFlipsEveryOtherCopy) {
    // Indices -4..11 over a 4-texel image: 3 2 1 0 | 0 1 2 3 | 3 2 1 0 | 0 1 2 3
    const int expected[] = {3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1, 2, 3};
    for (int i = -4; i < 12; ++i)
        EXPECT_EQ(*wrapTexelIndex(Wrap::MirroredRepeat, i, 4), expected[i + 4]) << i;
}

TEST(ReferenceWrap, ClampToEdgeAndBorder) {
    EXPECT_EQ(*wrapTexelIndex(Wrap::ClampToEdge, -100, 4), 0);
    EXPECT_EQ(*wrapTexelIndex(Wrap::ClampToEdge, 100, 4), 3);
    EXPECT_FALSE(wrapTexelIndex(Wrap::ClampToBorder, -1, 4).has_value());
    EXPECT_FALSE(wrapTexelIndex(Wrap::ClampToBorder, 4, 4).has_value());
    EXPECT_EQ(*wrapTexelIndex(Wrap::ClampToBorder, 2, 4), 2);
}

TEST(ReferenceSample, BilinearBetweenTexelCentres) {
    Image image(2, 1, 1, ColorSpace::Linear, Precision::F32);
    image.at(0, 0, 0) = 0.0f;
    image.at(1, 0, 0) = 1.0f;
    const SamplerDesc clamp = SamplerDesc::bilinear(Wrap::ClampToEdge);
    EXPECT_DOUBLE_EQ(sampleReference(image, clamp, 0.25, 0.5)[0], 0.0); // texel centre 0
    EXPECT_DOUBLE_EQ(sampleReference(image, clamp, 0.5, 0.5)[0], 0.5);  // half-way between the centres
    EXPECT_DOUBLE_EQ(sampleReference(image, clamp, 0.625, 0.5)[0], 0.75);
    // REPEAT blends the last texel with the first across the edge.
    EXPECT_DOUBLE_EQ(sampleReference(image, SamplerDesc::bilinear(Wrap::Repeat), 1.0, 0.5)[0], 0.5);
}

TEST(ReferenceSample, BorderColourOutside) {
    Image image(2, 2, 4, ColorSpace::Linear, Precision::F32);
    SamplerDesc border = SamplerDesc::nearest(Wrap::ClampToBorder);
    border.borderColor = {0.1f, 0.2f, 0.3f, 0.4f};
    const auto value = sampleReference(image, border, -0.5, 0.5);
    EXPECT_FLOAT_EQ(static_cast<float>(value[3]), 0.4f);
}

} // namespace
} // namespace texgraph
