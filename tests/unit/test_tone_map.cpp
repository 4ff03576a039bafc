// The tone curves' double-precision twins (tone_map.hpp) against what each curve is documented to do: PBR
// Neutral keeps base colours (less its 0.04 offset) and compresses only above 0.76; every curve keeps grey
// grey, rises with the light, starts at black and approaches white without passing it. The device's curves
// are held to these twins in test_value_range.cpp.
#include "texgraph/tone_map.hpp"

#include <gtest/gtest.h>

namespace texgraph {
namespace {

TEST(ToneMap, TheTableNamesEveryCurveOnce) {
    ASSERT_EQ(toneMappers().size(), 4u);
    for (const ToneMapperInfo& info : toneMappers()) {
        EXPECT_EQ(toneMapperFromName(info.name), info.mapper) << info.name;
        EXPECT_EQ(&toneMapperInfo(info.mapper), &info);
    }
    EXPECT_FALSE(toneMapperFromName("Neutral").has_value()); // names are lower case, as the options are
    EXPECT_FALSE(toneMapperFromName("filmic").has_value());
}

TEST(ToneMap, NoneClampsOnly) {
    EXPECT_EQ(toneMap(ToneMapper::None, {0.25, 1.5, -2.0}), glm::dvec3(0.25, 1.0, 0.0));
}

TEST(ToneMap, NeutralKeepsBaseColoursLessItsOffsetAndCompressesOnlyHighlights) {
    // Above the toe (every channel at least 0.08) and below the compression (peak - 0.04 under 0.76): the
    // colour less 0.04, exactly.
    for (const glm::dvec3 c : {glm::dvec3(0.5), glm::dvec3(0.1, 0.4, 0.79), glm::dvec3(0.08, 0.2, 0.3)})
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(toneMap(ToneMapper::Neutral, c)[k], c[k] - 0.04, 1e-15) << k;
    // The toe: x - 6.25 x^2 subtracted below 0.08, continuous with the 0.04 above (6.25 * 0.08^2 = 0.04).
    EXPECT_NEAR(toneMap(ToneMapper::Neutral, glm::dvec3(0.04)).r, 6.25 * 0.04 * 0.04, 1e-15);
    EXPECT_NEAR(toneMap(ToneMapper::Neutral, glm::dvec3(0.08 - 1e-9)).r, 0.04, 1e-8);
    EXPECT_EQ(toneMap(ToneMapper::Neutral, glm::dvec3(0.0)), glm::dvec3(0.0));
    // Above the compression the peak is 1 - d^2 / (peak + d - 0.76), d = 0.24: grey 1 gives 1 - 0.0576 /
    // 0.44.
    EXPECT_NEAR(toneMap(ToneMapper::Neutral, glm::dvec3(1.0)).r, 1.0 - 0.0576 / 0.44, 1e-12);
    // Continuous where the compression starts.
    EXPECT_NEAR(toneMap(ToneMapper::Neutral, glm::dvec3(0.8 - 1e-9)).r,
                toneMap(ToneMapper::Neutral, glm::dvec3(0.8 + 1e-9)).r, 1e-8);
    // A saturated highlight is desaturated towards white: its smallest channel rises relative to its peak.
    const glm::dvec3 orange = toneMap(ToneMapper::Neutral, {8.0, 2.0, 0.5});
    EXPECT_GT(orange.b / orange.r, (0.5 - 0.04) / (8.0 - 0.04));
}

TEST(ToneMap, EveryCurveKeepsGreyGreyRisesWithTheLightAndStaysWithinWhite) {
    for (const ToneMapperInfo& info : toneMappers()) {
        SCOPED_TRACE(info.name);
        double previous = -1.0;
        for (double stops = -12.0; stops <= 12.0; stops += 0.25) {
            const double light = std::exp2(stops);
            const glm::dvec3 mapped = toneMap(info.mapper, glm::dvec3(light));
            // Grey in, grey out: each curve's matrices keep white (their rows or columns sum to 1).
            EXPECT_NEAR(mapped.g, mapped.r, 2e-4) << light;
            EXPECT_NEAR(mapped.b, mapped.r, 2e-4) << light;
            EXPECT_GE(mapped.r, previous - 1e-12) << light; // never darker for more light
            EXPECT_GE(mapped.r, 0.0);
            EXPECT_LE(mapped.r, 1.0);
            previous = mapped.r;
        }
        EXPECT_LT(toneMap(info.mapper, glm::dvec3(0.0)).r, 1e-3);
        // A 4096-fold highlight is near white, except for none, which is white from 1 on.
        EXPECT_GT(toneMap(info.mapper, glm::dvec3(4096.0)).r, 0.95);
        // Negative light counts as none.
        EXPECT_EQ(toneMap(info.mapper, glm::dvec3(-1.0)), toneMap(info.mapper, glm::dvec3(0.0)));
    }
}

TEST(ToneMap, TheFilmicCurvesBendMidGreyAsDocumented) {
    // ACES with three.js's 1 / 0.6 boost lifts 0.18 (Hill's fit alone maps 0.18 to about 0.14), AgX leaves
    // it a little darker than the display's own 0.18 would be, Neutral takes off its offset.
    const double aces = toneMap(ToneMapper::Aces, glm::dvec3(0.18)).r;
    const double agx = toneMap(ToneMapper::Agx, glm::dvec3(0.18)).r;
    EXPECT_GT(aces, 0.18);
    EXPECT_LT(aces, 0.3);
    EXPECT_GT(agx, 0.1);
    EXPECT_LT(agx, 0.25);
    EXPECT_NEAR(toneMap(ToneMapper::Neutral, glm::dvec3(0.18)).r, 0.14, 1e-15);
}

} // namespace
} // namespace texgraph
