// No chart reads another chart's light: for points all over every chart's triangles, the 2 x 2 texels a
// bilinear lookup at the point's light-map coordinate touches all belong to that chart (covered by it, or
// dilated from it), whatever the padding, on flat scenes and on a sphere cut into many small charts.
#include "lightmap_test_support.hpp"
#include "texgraph/lightmap_bake.hpp"

#include <gtest/gtest.h>

namespace texgraph::lightmap {
namespace {

using namespace testing;

void expectNoBleeding(const Scene& scene, const BakeOptions& options) {
    const BakeResult result = bake(scene, options);
    const FootprintCheck check = checkBilinearFootprints(result);
    EXPECT_GT(check.points, 1000u);
    EXPECT_EQ(check.violations, 0u) << check.first;
    // Dilation fills each chart's whole rectangle from its own texels only.
    for (std::size_t c = 0; c < result.packed.charts.size(); ++c) {
        const ChartPlacement& rect = result.packed.placements[c];
        const Atlas& atlas = result.atlases[static_cast<std::size_t>(rect.atlas)];
        for (int y = rect.rectMin.y; y < rect.rectMin.y + rect.rectSize.y; ++y)
            for (int x = rect.rectMin.x; x < rect.rectMin.x + rect.rectSize.x; ++x)
                ASSERT_EQ(atlas.owner[static_cast<std::size_t>(y) * atlas.size() + x], static_cast<int>(c));
    }
}

TEST(LightmapBleeding, RoomChartsReadOnlyTheirOwnTexels) {
    for (int padding : {0, 1, 2, 4}) {
        SCOPED_TRACE("padding " + std::to_string(padding));
        expectNoBleeding(builtinScene("room"), smallBake(8, 256, padding));
    }
}

TEST(LightmapBleeding, SphereChartsReadOnlyTheirOwnTexels) {
    Scene scene;
    scene.meshes.push_back({"sphere", makeUvSphere(1.0f, 24, 12)});
    scene.lights.lights.push_back(PointLight{.position = {2, 2, 2}, .intensity = 10});
    for (double texelsPerUnit : {4.0, 16.0}) {
        SCOPED_TRACE("texels per unit " + std::to_string(texelsPerUnit));
        expectNoBleeding(scene, smallBake(texelsPerUnit, 256, 1));
    }
}

TEST(LightmapBleeding, DilationCopiesTheEdgeValueOutward) {
    // A floor under a directional light is uniform, so every dilated texel must hold that value exactly.
    Scene scene;
    scene.meshes.push_back(floorMesh(1.0f));
    scene.lights.lights.push_back(DirectionalLight{.direction = {0, -1, 0}, .irradiance = 1.25});
    const BakeResult result = bake(scene, smallBake(8, 64, 4));
    const Atlas& atlas = result.atlases.front();
    std::size_t dilated = 0;
    int maxRing = 0;
    for (std::size_t texel = 0; texel < atlas.kind.size(); ++texel)
        if (atlas.kind[texel] == TexelKind::Dilated) {
            ++dilated;
            maxRing = std::max(maxRing, atlas.dilationRing[texel]);
            EXPECT_FLOAT_EQ(atlas.irradiance.pixels[3 * texel], 1.25f);
        }
    EXPECT_GT(dilated, 0u);
    EXPECT_GE(maxRing, 3) << "a one-texel footprint ring and two of padding";
}

} // namespace
} // namespace texgraph::lightmap
