// SurfaceIrradiance, the per-pixel lighting a light map is measured against: the closed form of a point
// light over a plane, zero in a known shadow, and the very values the bake stores at its texel centres.
#include "texgraph/lightmap_bake.hpp"
#include "texgraph/lightmap_irradiance.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace texgraph::lightmap {
namespace {

const glm::dvec3 kUp(0.0, 1.0, 0.0);

TEST(SurfaceIrradiance, PointLightOverAPlaneIsTheClosedForm) {
    // plane-point: a 10 W/sr point light 2 m above the floor's centre; E = I cos(theta) / d^2 = I h / d^3.
    const SurfaceIrradiance lighting(builtinScene("plane-point"));
    for (const glm::dvec3 point : {glm::dvec3(0, 0, 0), glm::dvec3(1.5, 0, -0.5), glm::dvec3(-1.9, 0, 1.9)}) {
        const double d = glm::length(glm::dvec3(0, 2, 0) - point);
        const double expected = 10.0 * 2.0 / (d * d * d);
        const glm::dvec3 e = lighting.at(point, kUp, kUp);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(e[c], expected, 1e-12 * expected) << point.x << ", " << point.z;
    }
    // Seen from below (a one-sided surface facing away from the light): dark.
    EXPECT_EQ(lighting.at({0, 0, 0}, -kUp, -kUp), glm::dvec3(0.0));
}

TEST(SurfaceIrradiance, TheRoomsBoxShadowsTheFloorUnderIt) {
    const Scene room = builtinScene("room");
    const SurfaceIrradiance lighting(room);
    // Every light of the room is above the floor; the floor's point under the middle of the box sees none.
    double boxCentreX = 0.0, boxCentreZ = 0.0, minY = 1e9;
    const auto& box = room.meshes.back().geometry.vertices;
    for (const auto& v : box) {
        boxCentreX += v.position.x / static_cast<double>(box.size());
        boxCentreZ += v.position.z / static_cast<double>(box.size());
        minY = std::min(minY, static_cast<double>(v.position.y));
    }
    ASSERT_NEAR(minY, 0.0, 1e-6) << "the box stands on the floor";
    EXPECT_EQ(lighting.at({boxCentreX, 0.0, boxCentreZ}, kUp, kUp), glm::dvec3(0.0));
    // A floor point in the open, under the point light, is lit.
    EXPECT_GT(lighting.at({2.0, 0.0, 1.5}, kUp, kUp).r, 0.1);
}

TEST(SurfaceIrradiance, AgreesWithTheBakeAtTexelCentres) {
    const Scene scene = builtinScene("plane-point");
    const BakeResult baked = bake(scene, {.packing = {.texelsPerUnit = 8.0, .atlasSize = 64}});
    const SurfaceIrradiance lighting(scene);
    const Atlas& atlas = baked.atlases.at(0);
    std::size_t compared = 0;
    for (int y = 0; y < atlas.size(); ++y)
        for (int x = 0; x < atlas.size(); ++x) {
            const std::size_t texel = static_cast<std::size_t>(y * atlas.size() + x);
            if (atlas.kind[texel] != TexelKind::Covered) continue;
            const int chart = atlas.owner[texel];
            const auto& placement = baked.packed.placements[static_cast<std::size_t>(chart)];
            const glm::dvec3 point = baked.packed.charts[static_cast<std::size_t>(chart)].pointOnPlane(
                placement.planeFromAtlas({x + 0.5, y + 0.5}));
            const double expected = lighting.at(point, kUp, kUp).r;
            EXPECT_NEAR(atlas.irradiance.at(x, y, 0), expected, 1e-6 * expected) << x << ", " << y;
            ++compared;
        }
    EXPECT_EQ(compared, baked.stats.coveredTexels);
    EXPECT_GT(compared, 900u) << "a 4 x 4 m floor at 8 texels per metre";
}

} // namespace
} // namespace texgraph::lightmap
