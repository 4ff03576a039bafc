// The base-format table: names, stored channels and the swizzles that give the fixed-function (Cs, As).
#include "texgraph/base_format.hpp"

#include <array>
#include <gtest/gtest.h>
#include <string>

using texgraph::BaseFormat;
using S = texgraph::SwizzleSource;

namespace {

struct Expected {
    BaseFormat format;
    const char* name;
    int storedChannels;
    std::array<S, 4> swizzle;
};

const std::array<Expected, 6> expectedFormats{{
    {BaseFormat::Alpha, "ALPHA", 1, {S::Zero, S::Zero, S::Zero, S::Channel0}},
    {BaseFormat::Luminance, "LUMINANCE", 1, {S::Channel0, S::Channel0, S::Channel0, S::One}},
    {BaseFormat::LuminanceAlpha, "LUMINANCE_ALPHA", 2, {S::Channel0, S::Channel0, S::Channel0, S::Channel1}},
    {BaseFormat::Intensity, "INTENSITY", 1, {S::Channel0, S::Channel0, S::Channel0, S::Channel0}},
    {BaseFormat::Rgb, "RGB", 4, {S::Channel0, S::Channel1, S::Channel2, S::One}},
    {BaseFormat::Rgba, "RGBA", 4, {S::Channel0, S::Channel1, S::Channel2, S::Channel3}},
}};

class BaseFormatTable : public testing::TestWithParam<Expected> {};

} // namespace

TEST_P(BaseFormatTable, MatchesTheFixedFunctionDefinition) {
    const Expected& expected = GetParam();
    const texgraph::BaseFormatInfo& info = texgraph::baseFormatInfo(expected.format);
    EXPECT_EQ(info.format, expected.format);
    EXPECT_EQ(info.name, expected.name);
    EXPECT_EQ(info.storedChannels, expected.storedChannels);
    EXPECT_EQ(info.swizzle, expected.swizzle);
}

TEST_P(BaseFormatTable, NameRoundTrips) {
    const Expected& expected = GetParam();
    EXPECT_EQ(texgraph::baseFormatFromName(expected.name), expected.format);
    EXPECT_EQ(texgraph::baseFormatFromName(texgraph::baseFormatInfo(expected.format).name), expected.format);
}

TEST_P(BaseFormatTable, SwizzleReadsOnlyStoredChannels) {
    const texgraph::BaseFormatInfo& info = texgraph::baseFormatInfo(GetParam().format);
    for (S source : info.swizzle) {
        if (source == S::Zero || source == S::One) continue;
        EXPECT_LT(static_cast<int>(source) - static_cast<int>(S::Channel0), info.storedChannels);
    }
}

INSTANTIATE_TEST_SUITE_P(AllSix, BaseFormatTable, testing::ValuesIn(expectedFormats),
                         [](const testing::TestParamInfo<Expected>& info) {
                             return std::string(info.param.name);
                         });

TEST(BaseFormatName, UnknownNamesAreRejected) {
    EXPECT_EQ(texgraph::baseFormatFromName(""), std::nullopt);
    EXPECT_EQ(texgraph::baseFormatFromName("BGRA"), std::nullopt);
    EXPECT_EQ(texgraph::baseFormatFromName("rgba"), std::nullopt);
    EXPECT_EQ(texgraph::baseFormatFromName("RGBA "), std::nullopt);
    EXPECT_EQ(texgraph::baseFormatFromName("LUMINANCE_"), std::nullopt);
}
