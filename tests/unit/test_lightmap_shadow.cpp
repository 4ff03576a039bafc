// A shadow lands where geometry puts it: a square 1 m above a floor, under a directional light, shadows the
// square moved along the light by (dx, dz) / -dy. Texels more than a texel inside that shadow are dark,
// more than a texel outside it are fully lit, and along a line across it the lit-dark transitions lie within
// a texel of the predicted edges.
#include "lightmap_test_support.hpp"
#include "texgraph/lightmap_bake.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::lightmap {
namespace {

using namespace testing;

constexpr double kTexelsPerUnit = 16.0;
constexpr double kHeight = 1.0;
// The occluder spans [x0, x1] x [z0, z1] at y = kHeight; offsets keep its shadow edges off texel edges.
constexpr double kX0 = -0.53, kX1 = 0.41, kZ0 = -0.47, kZ1 = 0.38;
const glm::dvec3 kDirection = glm::normalize(glm::dvec3(0.5, -1.0, 0.25));
constexpr double kIrradiance = 1.5;

struct Rect {
    double x0, x1, z0, z1;
    // Signed distance from the rectangle's boundary, positive inside (in world units, along the axes).
    double inside(double x, double z) const { return std::min({x - x0, x1 - x, z - z0, z1 - z}); }
};

Rect predictedShadow() {
    const double dx = kDirection.x / -kDirection.y * kHeight, dz = kDirection.z / -kDirection.y * kHeight;
    return {kX0 + dx, kX1 + dx, kZ0 + dz, kZ1 + dz};
}

class LightmapShadow : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        Scene scene;
        scene.meshes.push_back(floorMesh(2.0f, 2));
        // The occluder faces down (its light-map side is irrelevant here); rays hit both sides.
        scene.meshes.push_back({"occluder", makeQuad({float(kX0), float(kHeight), float(kZ0)},
                                                     {float(kX1 - kX0), 0, 0}, {0, 0, float(kZ1 - kZ0)})});
        scene.lights.lights.push_back(
            DirectionalLight{.direction = kDirection, .color = {1, 1, 1}, .irradiance = kIrradiance});
        result_ = new BakeResult(bake(scene, smallBake(kTexelsPerUnit, 128)));
    }
    static void TearDownTestSuite() { delete result_; }

    // The floor's covered texels: world point and irradiance.
    static std::vector<std::pair<glm::dvec3, double>> floorTexels() {
        std::vector<std::pair<glm::dvec3, double>> texels;
        forEachCoveredTexel(*result_, [&](int a, int x, int y, int chart) {
            if (result_->packed.charts[static_cast<std::size_t>(chart)].mesh != 0) return;
            texels.emplace_back(texelCentreOnPlane(*result_, chart, x, y),
                                result_->atlases[static_cast<std::size_t>(a)].irradiance.at(x, y, 0));
        });
        return texels;
    }
    static BakeResult* result_;
};
BakeResult* LightmapShadow::result_ = nullptr;

TEST_F(LightmapShadow, TexelsInsideAreDarkAndOutsideAreLit) {
    const Rect shadow = predictedShadow();
    const double lit = kIrradiance * -kDirection.y;
    const double texel = 1.0 / kTexelsPerUnit;
    std::size_t dark = 0, bright = 0;
    for (const auto& [p, value] : floorTexels()) {
        const double inside = shadow.inside(p.x, p.z);
        if (inside > texel) {
            EXPECT_EQ(value, 0.0f) << "in the shadow at (" << p.x << ", " << p.z << ")";
            ++dark;
        } else if (inside < -texel) {
            EXPECT_NEAR(value, lit, 1e-5 * lit) << "lit at (" << p.x << ", " << p.z << ")";
            ++bright;
        }
    }
    EXPECT_GT(dark, 100u);
    EXPECT_GT(bright, 3000u);
}

TEST_F(LightmapShadow, EdgesAlongALineAreWithinATexelOfTheGeometry) {
    const Rect shadow = predictedShadow();
    const double texel = 1.0 / kTexelsPerUnit;
    const double lit = kIrradiance * -kDirection.y;
    // Along x: the row of texels whose centres are nearest the line z = middle of the shadow (and along z
    // at the middle x); each transition is placed halfway between the last lit and the first dark centre.
    struct Line {
        bool alongX;
        double at, edge0, edge1;
    };
    for (const Line& line : {Line{true, 0.5 * (shadow.z0 + shadow.z1), shadow.x0, shadow.x1},
                             Line{false, 0.5 * (shadow.x0 + shadow.x1), shadow.z0, shadow.z1}}) {
        std::vector<std::pair<double, bool>> samples; // coordinate along the line, dark?
        for (const auto& [p, value] : floorTexels()) {
            const double across = line.alongX ? p.z : p.x;
            if (std::abs(across - line.at) <= 0.5 * texel)
                samples.emplace_back(line.alongX ? p.x : p.z, value < 0.5 * lit);
        }
        std::sort(samples.begin(), samples.end());
        ASSERT_GT(samples.size(), 50u);
        std::vector<double> transitions;
        for (std::size_t i = 1; i < samples.size(); ++i)
            if (samples[i].second != samples[i - 1].second)
                transitions.push_back(0.5 * (samples[i].first + samples[i - 1].first));
        ASSERT_EQ(transitions.size(), 2u) << "one shadow crossed: lit, dark, lit";
        const double error0 = std::abs(transitions[0] - line.edge0) / texel;
        const double error1 = std::abs(transitions[1] - line.edge1) / texel;
        std::cout << "shadow edges along " << (line.alongX ? "x" : "z") << ": " << error0 << " and " << error1
                  << " texels from the geometry\n";
        EXPECT_LE(error0, 1.0);
        EXPECT_LE(error1, 1.0);
    }
}

} // namespace
} // namespace texgraph::lightmap
