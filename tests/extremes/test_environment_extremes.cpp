// The environment maps at their singular directions. On the CPU (environment_map.hpp's table): the sphere
// map's R = (0, 0, -1), cube edges and corners, lat/long's poles and seam, the paraboloids' seam and their
// other side, zero and NaN directions. On the device: a mirror whose reflected direction sweeps through each
// of those directions (a square seen head-on, its vertex normals tilted about the normal that reflects the
// view exactly there), per pixel and per vertex, in every form, against the double-precision reference,
// with no NaN or infinite pixel, and the pixel at the singular direction itself within the values the map
// holds for that direction.
#include "directions.hpp"
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "mesh_render.hpp"
#include "reference/reference_sampling.hpp"
#include "technique_check.hpp"
#include "texgraph/environment_map.hpp"
#include "texgraph/environment_technique.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/technique_names.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>
#include <iostream>
#include <limits>

namespace texgraph::testing {
namespace {

bool finite(const EnvironmentCoordinate& c) {
    return std::isfinite(c.st.x) && std::isfinite(c.st.y);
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

// Seen head-on by the orthographic camera, every view direction is u = (0, 0, -1), and eye space is world
// space. A normal n reflects u into u - 2 n (n . u): R = d needs n along u - d, or for d = u any n
// perpendicular to u. Each vertex's normal is that one tilted by `tilt` towards its corner, so that per pixel
// the reflected direction sweeps through d at the square's centre.
MeshData mirrorThrough(const glm::dvec3& direction, double tilt) {
    const glm::dvec3 u(0.0, 0.0, -1.0);
    const glm::dvec3 centre =
        glm::length(u - direction) < 1e-12 ? glm::dvec3(1.0, 0.0, 0.0) : glm::normalize(u - direction);
    const glm::dvec3 a = glm::normalize(
        glm::cross(centre, std::abs(centre.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0)));
    const glm::dvec3 b = glm::cross(centre, a);
    MeshData square = makePlane(1.0f, glm::vec2(0.0f), glm::vec2(1.0f));
    for (auto& vertex : square.vertices)
        vertex.normal = glm::vec3(
            glm::normalize(centre + tilt * (double(vertex.position.x) * a + double(vertex.position.y) * b)));
    return square;
}

struct SingularCase {
    const char* name;
    EnvironmentMapKind map;
    glm::dvec3 direction;
};

class SingularDirections : public GpuTest, public ::testing::WithParamInterface<SingularCase> {};

TEST_P(SingularDirections, MirrorsSweepingThroughThemMatchTheReference) {
    const SingularCase& c = GetParam();
    const glm::dvec3 direction = glm::normalize(c.direction);
    const MeshData square = mirrorThrough(direction, 0.2);
    // An odd size puts a pixel centre on the square's centre, where the direction is the singular one.
    const MeshView view{.camera = Camera::orthographicOverSquare(), .width = 33, .height = 33};
    for (const Evaluation evaluation : {Evaluation::PerPixel, Evaluation::PerVertex}) {
        const Technique technique =
            reflectiveTechnique(std::string(c.name) + "-" + std::string(evaluationName(evaluation)),
                                {.map = c.map, .size = 32, .evaluation = evaluation});
        // Bilinear lookups: float and double coordinates agree to the filter's weight steps, except at the
        // singular pixel itself, where float and double may pick different texels of those that hold the
        // direction (the sphere map's rim, a pole's row): 3 pixels of the 1089 may differ by more than
        // 2/255 (that pixel is checked on its own below).
        FormBounds bounds;
        bounds.fused = bounds.multipass32 = 2.0;
        bounds.multipass16 = 2.5;
        bounds.fraction = 3.0 / 1089.0;
        bounds.hardFail = 255.0;
        expectFormsMatchReference(engine(), "singular-" + technique.name, technique, square, view, bounds,
                                  900);
        const Image image = renderTechniqueMesh(engine(), technique, Form::MultiTexture,
                                                IntermediatePrecision::Rgba32F, square, view);
        EXPECT_EQ(countNonFinite(image), 0u) << technique.name;
        if (evaluation == Evaluation::PerPixel) {
            // At the singular direction itself a representation may hold several texels for one direction
            // (the sphere map's whole rim, a lat/long pole's whole row): its answer there is any value its
            // CPU lookups take on a ring 1e-6 around the direction. The pixel must lie in that range,
            // widened by the filter's weight steps (2/255).
            const EnvironmentImages map = environmentImagesOf(technique.stages[0].texture, {});
            const glm::dvec3 a = glm::normalize(glm::cross(direction, glm::dvec3(0.3, 0.5, 0.7)));
            const glm::dvec3 b = glm::cross(direction, a);
            glm::dvec3 low(1e30), high(-1e30);
            for (int k = 0; k < 32; ++k) {
                const double angle = glm::two_pi<double>() * k / 32.0;
                const glm::dvec3 near =
                    glm::normalize(direction + 1e-6 * (std::cos(angle) * a + std::sin(angle) * b));
                const glm::dvec3 value = glm::clamp(sampleEnvironment(map, near), 0.0, 1.0);
                low = glm::min(low, value);
                high = glm::max(high, value);
            }
            double outside = 0.0, range = 0.0;
            for (int ch = 0; ch < 3; ++ch) {
                const double v = image.at(16, 16, ch);
                outside = std::max({outside, (low[ch] - v) * 255.0, (v - high[ch]) * 255.0});
                range = std::max(range, (high[ch] - low[ch]) * 255.0);
            }
            std::cout << technique.name << ": the pixel at the singular direction lies " << outside
                      << "/255 outside the map's own values there (which span " << range << "/255)\n";
            EXPECT_LE(outside, 2.0) << technique.name;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    Maps, SingularDirections,
    ::testing::Values(SingularCase{"sphere-rim", EnvironmentMapKind::Sphere, {0, 0, -1}},
                      SingularCase{"latlong-north-pole", EnvironmentMapKind::LatLong, {0, 0, 1}},
                      SingularCase{"latlong-south-pole", EnvironmentMapKind::LatLong, {0, 0, -1}},
                      SingularCase{"latlong-seam", EnvironmentMapKind::LatLong, {-1, 0, 0.3}},
                      SingularCase{"cube-corner", EnvironmentMapKind::Cube, {1, 1, 1}},
                      SingularCase{"cube-edge", EnvironmentMapKind::Cube, {1, 0, -1}},
                      SingularCase{"paraboloid-seam", EnvironmentMapKind::DualParaboloid, {0.6, -0.8, 0}}),
    [](const auto& info) {
        std::string name = info.param.name;
        std::replace(name.begin(), name.end(), '-', '_');
        return name;
    });

} // namespace
} // namespace texgraph::testing
