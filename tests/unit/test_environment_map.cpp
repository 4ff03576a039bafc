// The environment-map table (environment_map.hpp): each representation's direction -> coordinate ->
// direction round trip, its extremes (the sphere map's singular direction, cube edges and corners, lat/long's
// poles and seam, the paraboloids' rim, zero and NaN directions), its sampling uniformity in numbers, and a
// map made from the closed-form environment converging to it as the resolution grows.
#include "random_directions.hpp"
#include "texgraph/environment_map.hpp"
#include "texgraph/reference_sampling.hpp"

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>
#include <iostream>
#include <limits>

namespace texgraph {
namespace {

// atan2 of the cross and dot products: accurate for tiny angles, where acos is not.
double degreesBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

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

// R = (0, 0, -1) is the sphere map's one singular direction (m = 0): it and its neighbours within 1e-7 land
// on the rim, finite; the other representations are regular there.
TEST(EnvironmentMapExtremes, TheSphereMapsSingularDirectionLandsOnTheRim) {
    for (const glm::dvec3 d : {glm::dvec3(0, 0, -1), glm::dvec3(1e-7, 0, -1), glm::dvec3(0, -1e-7, -1),
                               glm::dvec3(3e-8, 4e-8, -1)}) {
        for (const EnvironmentMapKind kind : kEnvironmentMapKinds)
            EXPECT_TRUE(finite(environmentCoordinate(kind, d))) << environmentMapKindName(kind);
        const EnvironmentCoordinate c = environmentCoordinate(EnvironmentMapKind::Sphere, d);
        const double radius = glm::length(glm::dvec2(2.0 * c.st.x - 1.0, 1.0 - 2.0 * c.st.y));
        EXPECT_NEAR(radius, 1.0, 1e-6) << d.x << " " << d.y;
    }
    // Off-axis neighbours keep their azimuth on the rim: (1e-7, 0, -1) is the rim's +x point.
    const EnvironmentCoordinate right = environmentCoordinate(EnvironmentMapKind::Sphere, {1e-7, 0, -1});
    EXPECT_NEAR(right.st.x, 1.0, 1e-6);
    EXPECT_NEAR(right.st.y, 0.5, 1e-6);
}

// Vulkan's face selection: z wins ties, then y. The corner (1, 1, 1) is +Z's corner (s, t) = (1, 0), the edge
// (1, 1, 0) is +Y's edge at (1, 1/2).
TEST(EnvironmentMapExtremes, CubeEdgesAndCornersFollowVulkansTieOrder) {
    const EnvironmentCoordinate corner = environmentCoordinate(EnvironmentMapKind::Cube, {1, 1, 1});
    EXPECT_EQ(corner.layer, 4);
    EXPECT_DOUBLE_EQ(corner.st.x, 1.0);
    EXPECT_DOUBLE_EQ(corner.st.y, 0.0);
    const EnvironmentCoordinate edge = environmentCoordinate(EnvironmentMapKind::Cube, {1, 1, 0});
    EXPECT_EQ(edge.layer, 2);
    EXPECT_DOUBLE_EQ(edge.st.x, 1.0);
    EXPECT_DOUBLE_EQ(edge.st.y, 0.5);
    const EnvironmentCoordinate xz = environmentCoordinate(EnvironmentMapKind::Cube, {-1, 0, 1});
    EXPECT_EQ(xz.layer, 4);
    // Just off the corner, each side of it: the same point of the cube, on three faces.
    for (const glm::dvec3 d :
         {glm::dvec3(1 + 1e-12, 1, 1), glm::dvec3(1, 1 + 1e-12, 1), glm::dvec3(1, 1, 1 + 1e-12)}) {
        const EnvironmentCoordinate c = environmentCoordinate(EnvironmentMapKind::Cube, d);
        const auto back = environmentDirection(EnvironmentMapKind::Cube, c.layer, c.st);
        ASSERT_TRUE(back);
        EXPECT_LT(degreesBetween(*back, {1, 1, 1}), 1e-9);
    }
}

// Lat/long: the poles (Rx = Ry = 0) land in the middle column of the top and bottom rows; the seam at
// azimuth pi is s = 0 on one side and 1 on the other, and a lookup across it wraps, so both sides agree.
TEST(EnvironmentMapExtremes, LatLongPolesAndSeamAreFinite) {
    const EnvironmentCoordinate north = environmentCoordinate(EnvironmentMapKind::LatLong, {0, 0, 1});
    EXPECT_DOUBLE_EQ(north.st.x, 0.5);
    EXPECT_DOUBLE_EQ(north.st.y, 0.0);
    const EnvironmentCoordinate south = environmentCoordinate(EnvironmentMapKind::LatLong, {0, 0, -1});
    EXPECT_DOUBLE_EQ(south.st.y, 1.0);
    const EnvironmentCoordinate above = environmentCoordinate(EnvironmentMapKind::LatLong, {-1, 1e-12, 0});
    const EnvironmentCoordinate below = environmentCoordinate(EnvironmentMapKind::LatLong, {-1, -1e-12, 0});
    EXPECT_NEAR(above.st.x, 1.0, 1e-9);
    EXPECT_NEAR(below.st.x, 0.0, 1e-9);
    const EnvironmentImages map =
        makeEnvironmentImages(EnvironmentMapKind::LatLong, 32, proceduralEnvironment);
    const glm::dvec3 a = sampleEnvironment(map, {-1, 1e-12, 0.3}),
                     b = sampleEnvironment(map, {-1, -1e-12, 0.3});
    EXPECT_LT(glm::length(a - b), 1e-6) << "the lookup wraps across the seam";
    for (const glm::dvec3 d : {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), glm::dvec3(1e-300, 0, 1)})
        EXPECT_TRUE(std::isfinite(sampleEnvironment(map, d).x));
}

// The paraboloids meet at Rz = 0 on the circle of radius 1/2: directions 1e-7 above and below land on the two
// layers at the same coordinate.
TEST(EnvironmentMapExtremes, ParaboloidsAreContinuousAcrossRzZero) {
    for (const glm::dvec3 horizontal :
         {glm::dvec3(1, 0, 0), glm::dvec3(0.6, -0.8, 0), glm::dvec3(-1, 1, 0)}) {
        const EnvironmentCoordinate front =
            environmentCoordinate(EnvironmentMapKind::DualParaboloid, horizontal + glm::dvec3(0, 0, 1e-7));
        const EnvironmentCoordinate back =
            environmentCoordinate(EnvironmentMapKind::DualParaboloid, horizontal - glm::dvec3(0, 0, 1e-7));
        const EnvironmentCoordinate exact =
            environmentCoordinate(EnvironmentMapKind::DualParaboloid, horizontal);
        EXPECT_EQ(front.layer, 0);
        EXPECT_EQ(back.layer, 1);
        EXPECT_EQ(exact.layer, 0) << "Rz = 0 belongs to the front map";
        EXPECT_LT(glm::length(front.st - back.st), 1e-6);
        EXPECT_NEAR(glm::length(2.0 * exact.st - 1.0), 1.0, 1e-12) << "on the rim";
    }
}

TEST(EnvironmentMapExtremes, ZeroAndNaNDirectionsGiveFiniteCoordinates) {
    const double nan = std::numeric_limits<double>::quiet_NaN(),
                 inf = std::numeric_limits<double>::infinity();
    for (const EnvironmentMapKind kind : kEnvironmentMapKinds)
        for (const glm::dvec3 d :
             {glm::dvec3(0.0), glm::dvec3(nan, 0, 1), glm::dvec3(inf, 1, 0), glm::dvec3(1e-300, 0, 0)}) {
            const EnvironmentCoordinate c = environmentCoordinate(kind, d);
            EXPECT_TRUE(finite(c)) << environmentMapKindName(kind);
            EXPECT_GE(c.layer, 0);
            EXPECT_LT(c.layer, environmentLayerCount(kind));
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

namespace texgraph {
namespace {

// Looked up from the other side, a paraboloid map must be transparent (alpha 0), so that DECAL shows the
// other map: straight out along an axis too, where the inscribed disc touches the image's edge (a clamped
// lookup there read the rim's opaque texels, a visible line down the reflection).
TEST(EnvironmentMapExtremes, ParaboloidsAreTransparentFromTheOtherSide) {
    const EnvironmentImages map =
        makeEnvironmentImages(EnvironmentMapKind::DualParaboloid, 64, proceduralEnvironment);
    const SamplerDesc clamped = SamplerDesc::bilinear(Wrap::ClampToEdge);
    int checked = 0;
    for (int layer = 0; layer < 2; ++layer)
        for (const double z : {-0.1, -0.3, -0.7, -0.999, -1.0})
            for (int step = 0; step < 72; ++step) {
                const double azimuth = glm::radians(5.0 * step), ring = std::sqrt(1.0 - z * z);
                const glm::dvec3 facingAway(ring * std::cos(azimuth), ring * std::sin(azimuth),
                                            layer == 0 ? z : -z);
                const glm::dvec2 st = paraboloidCoordinate(layer, facingAway);
                ASSERT_TRUE(std::isfinite(st.x) && std::isfinite(st.y));
                const auto value =
                    sampleReference(map.layers[static_cast<std::size_t>(layer)], clamped, st.x, st.y);
                EXPECT_EQ(value[3], 0.0) << "layer " << layer << " z " << z << " azimuth " << 5 * step;
                ++checked;
            }
    EXPECT_EQ(checked, 720);
    // And continuous at the rim: 1e-7 past it, still at the rim.
    const glm::dvec2 justPast = paraboloidCoordinate(0, {1.0, 0.0, -1e-7});
    EXPECT_NEAR(justPast.x, 1.0, 1e-6);
    EXPECT_NEAR(justPast.y, 0.5, 1e-6);
}

} // namespace
} // namespace texgraph
