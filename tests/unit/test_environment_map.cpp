// The environment-map table (environment_map.hpp): each representation's direction -> coordinate ->
// direction round trip, its sampling uniformity in numbers, and a map made from the closed-form environment
// converging to it as the resolution grows. Its extremes are in tests/extremes/.
#include "directions.hpp"
#include "reference/reference_sampling.hpp"
#include "texgraph/environment_map.hpp"

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>
#include <iostream>
#include <limits>

namespace texgraph {
namespace {

using testing::degreesBetween;

std::vector<glm::dvec3> directions(int count) {
    return testing::randomUnitDirections(count, 7);
}

bool finite(const EnvironmentCoordinate& c) {
    return std::isfinite(c.st.x) && std::isfinite(c.st.y);
}

TEST(EnvironmentMap, NamesRoundTrip) {
    for (const EnvironmentMapKind kind : kEnvironmentMapKinds)
        EXPECT_EQ(environmentMapKindFromName(environmentMapKindName(kind)), kind);
    EXPECT_FALSE(environmentMapKindFromName("MIRROR_BALL"));
}

TEST(EnvironmentMap, DirectionsSurviveTheRoundTripInEveryRepresentation) {
    for (const EnvironmentMapKind kind : kEnvironmentMapKinds) {
        double worst = 0.0;
        for (const glm::dvec3& d : directions(20000)) {
            const EnvironmentCoordinate c = environmentCoordinate(kind, d);
            ASSERT_TRUE(finite(c));
            EXPECT_GE(c.st.x, 0.0);
            EXPECT_LE(c.st.x, 1.0);
            EXPECT_GE(c.st.y, 0.0);
            EXPECT_LE(c.st.y, 1.0);
            const auto back = environmentDirection(kind, c.layer, c.st);
            ASSERT_TRUE(back) << environmentMapKindName(kind);
            worst = std::max(worst, degreesBetween(*back, d));
        }
        // The sphere map is ill-conditioned near its rim: an angle there is squeezed into a sliver of radius.
        EXPECT_LT(worst, kind == EnvironmentMapKind::Sphere ? 1e-4 : 1e-9) << environmentMapKindName(kind);
    }
}

TEST(EnvironmentMap, TexelCentresMapBackToThemselves) {
    for (const EnvironmentMapKind kind : kEnvironmentMapKinds) {
        const glm::ivec2 size = environmentLayerSize(kind, 32);
        for (int layer = 0; layer < environmentLayerCount(kind); ++layer)
            for (int y = 0; y < size.y; ++y)
                for (int x = 0; x < size.x; ++x) {
                    const glm::dvec2 st((x + 0.5) / size.x, (y + 0.5) / size.y);
                    const auto direction = environmentDirection(kind, layer, st);
                    if (!direction) continue;
                    const EnvironmentCoordinate c = environmentCoordinate(kind, *direction);
                    EXPECT_EQ(c.layer, layer);
                    EXPECT_NEAR(c.st.x, st.x, 1e-9) << environmentMapKindName(kind);
                    EXPECT_NEAR(c.st.y, st.y, 1e-9) << environmentMapKindName(kind);
                }
    }
}

// The lecture's "highly non-uniform sampling", in numbers: the largest texel's solid angle over the smallest
// one's, and the worst texel's stretch. Cube: 3 sqrt(3) = 5.2 as the faces get finer, mildly stretched at the
// corners; paraboloid: 4 (centre against rim) and conformal (square texels stay square); the lecture's
// lat/long (rows linear in Rz) and the sphere map (Lambert's azimuthal projection) are both equal-area, 1,
// and pay in shape instead: lat/long's texels are squeezed to slivers at the poles and the sphere map's at
// its rim, the one direction (0, 0, -1) smeared around the whole circle.
TEST(EnvironmentMap, SamplingUniformityInNumbers) {
    for (const EnvironmentMapKind kind : kEnvironmentMapKinds) {
        const SamplingUniformity u = samplingUniformity(kind, 64);
        std::cout << environmentMapKindName(kind) << " at 64: largest/smallest texel solid angle "
                  << u.largestOverSmallest << ", worst anisotropy " << u.worstAnisotropy << ", total "
                  << u.totalSolidAngle / glm::pi<double>() << " pi over " << u.texels << " texels\n";
        EXPECT_NEAR(u.totalSolidAngle, 4.0 * glm::pi<double>(),
                    kind == EnvironmentMapKind::Sphere ? 0.3 : 0.05)
            << environmentMapKindName(kind);
    }
    const SamplingUniformity cube = samplingUniformity(EnvironmentMapKind::Cube, 64);
    const SamplingUniformity paraboloid = samplingUniformity(EnvironmentMapKind::DualParaboloid, 64);
    const SamplingUniformity latLong = samplingUniformity(EnvironmentMapKind::LatLong, 64);
    const SamplingUniformity sphere = samplingUniformity(EnvironmentMapKind::Sphere, 64);
    EXPECT_NEAR(cube.largestOverSmallest, 5.0, 0.3);
    EXPECT_LT(cube.worstAnisotropy, 2.0);
    EXPECT_NEAR(paraboloid.largestOverSmallest, 4.0, 0.3);
    EXPECT_LT(paraboloid.worstAnisotropy, 1.001);
    EXPECT_LT(latLong.largestOverSmallest, 1.01);
    EXPECT_GT(latLong.worstAnisotropy, 15.0);
    EXPECT_LT(sphere.largestOverSmallest, 1.01);
    EXPECT_GT(sphere.worstAnisotropy, 20.0);
}

// Each representation made from the closed-form environment and looked up bilinearly: the RMS error over
// random directions against the exact radiance falls as the resolution doubles.
TEST(EnvironmentMap, MapsConvergeToTheClosedFormEnvironment) {
    const auto sample = directions(4000);
    for (const EnvironmentMapKind kind : kEnvironmentMapKinds) {
        double previous = std::numeric_limits<double>::infinity();
        for (const int size : {32, 64, 128}) {
            const EnvironmentImages map = makeEnvironmentImages(kind, size, proceduralEnvironment);
            double sumSquares = 0.0;
            for (const glm::dvec3& d : sample) {
                const glm::dvec3 error = sampleEnvironment(map, d) - proceduralEnvironment(d);
                sumSquares += glm::dot(error, error) / 3.0;
            }
            const double rms = std::sqrt(sumSquares / static_cast<double>(sample.size()));
            std::cout << environmentMapKindName(kind) << " " << size << ": RMS error " << rms << "\n";
            EXPECT_TRUE(std::isfinite(rms));
            EXPECT_LT(rms, previous) << environmentMapKindName(kind) << " at " << size;
            previous = rms;
        }
    }
}

} // namespace
} // namespace texgraph

namespace texgraph {
namespace {

// The lat/long sampling gradient: the seam's jump is taken the short way round, the equator keeps its step,
// and towards a pole s's step is limited to the angle it covers.
TEST(LatLongGradient, WrapsAtTheSeamAndShrinksTowardsThePoles) {
    const glm::dvec2 acrossSeam = latLongGradient({0.995, 0.5}, {-0.99, 0.001});
    EXPECT_NEAR(acrossSeam.x, 0.01, 1e-12);
    EXPECT_EQ(acrossSeam.y, 0.001);
    const glm::dvec2 equator = latLongGradient({0.3, 0.5}, {0.002, 0.001});
    EXPECT_EQ(equator, glm::dvec2(0.002, 0.001));
    // Near the +z pole (t = 1e-4, a ring of radius 0.02) a step of 0.3 in s covers about 0.04 radians.
    const glm::dvec2 nearPole = latLongGradient({0.3, 1e-4}, {0.3, 0.0});
    const double ring = std::sqrt(1.0 - std::pow(1.0 - 2e-4, 2.0));
    EXPECT_NEAR(nearPole.x, 0.3 * ring, 1e-9);
    for (const double t : {0.0, 1.0}) {
        const glm::dvec2 atPole = latLongGradient({0.5, t}, {0.4, 0.0});
        EXPECT_TRUE(std::isfinite(atPole.x) && std::isfinite(atPole.y));
        EXPECT_LE(std::abs(atPole.x), 0.4);
    }
}

} // namespace
} // namespace texgraph
