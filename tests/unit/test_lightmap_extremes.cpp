// The bake at its extremes: degenerate and sliver triangles, charts and meshes larger than an atlas, no
// light at all, lights on or inside a surface, and a bake that does not depend on its thread count. No
// result may hold NaN or infinity.
#include "lightmap_test_support.hpp"
#include "texgraph/error.hpp"
#include "texgraph/lightmap_bake.hpp"

#include <gtest/gtest.h>
#include <limits>

namespace texgraph::lightmap {
namespace {

using namespace testing;

void addTriangle(MeshData& mesh, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (const glm::vec3& p : {a, b, c}) {
        Vertex v;
        v.position = p;
        v.normal = {0, 1, 0};
        mesh.vertices.push_back(v);
    }
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2});
}

std::string errorOf(const Scene& scene, const BakeOptions& options) {
    try {
        bake(scene, options);
    } catch (const Error& error) {
        return error.what();
    }
    return "no error";
}

TEST(LightmapExtremes, ZeroAreaTrianglesAreSkippedAndSliversStillGetLight) {
    Scene scene;
    SceneMesh mesh = floorMesh(1.0f);
    addTriangle(mesh.geometry, {0, 0.5f, 0}, {1, 0.5f, 0}, {2, 0.5f, 0}); // collinear: zero area
    addTriangle(mesh.geometry, {0, 0.5f, 0}, {0, 0.5f, 0}, {1, 0.5f, 1}); // a repeated corner
    addTriangle(mesh.geometry, {-1, 0.2f, 1.5f}, {0, 0.2f, 1.5001f},
                {1, 0.2f, 1.5f}); // a sliver, 0.1 mm wide
    const float nan = std::numeric_limits<float>::quiet_NaN();
    addTriangle(mesh.geometry, {nan, 0, 0}, {1, 0, 0}, {0, 0, 1}); // not finite
    scene.meshes.push_back(mesh);
    scene.lights.lights.push_back(PointLight{.position = {0, 2, 0}, .intensity = 4});
    const BakeResult result = bake(scene, smallBake(8, 64));
    EXPECT_TRUE(allFinite(result));
    EXPECT_EQ(result.stats.skippedTriangles, 3u);
    EXPECT_GE(result.stats.fallbackTexels, 1u) << "the sliver holds no texel centre";
    // The sliver's one texel is lit like the point it was baked at.
    bool sliverLit = false;
    for (std::size_t c = 0; c < result.packed.charts.size(); ++c)
        if (result.packed.charts[c].triangles == std::vector<std::uint32_t>{4}) {
            const auto& atlas = result.atlases[0];
            for (std::size_t texel = 0; texel < atlas.owner.size(); ++texel)
                if (atlas.owner[texel] == static_cast<int>(c) && atlas.kind[texel] == TexelKind::Covered)
                    sliverLit = atlas.irradiance.pixels[3 * texel] > 0.1f;
        }
    EXPECT_TRUE(sliverLit);
    const BakedMesh& baked = result.meshes[0];
    for (std::size_t i = 0; i < baked.geometry.vertices.size(); ++i) {
        const glm::vec2 uv = baked.geometry.vertices[i].uv1;
        EXPECT_TRUE(uv.x >= 0.0f && uv.x <= 1.0f && uv.y >= 0.0f && uv.y <= 1.0f) << i;
    }
    for (std::uint32_t t : {2u, 3u, 5u}) // skipped triangles' corners sit at (0, 0)
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(baked.geometry.vertices[baked.geometry.indices[3 * t + k]].uv1, glm::vec2(0.0f));
    EXPECT_EQ(checkBilinearFootprints(result).violations, 0u);
}

TEST(LightmapExtremes, AChartLargerThanTheAtlasIsSplitAndStillMatchesTheClosedForm) {
    // A 6 x 1 m strip at 16 texels per metre needs a 100 x 20 rectangle; halves of 52 x 20 fit a 64 atlas.
    Scene scene;
    MeshData strip;
    for (int i = 0; i < 12; ++i) {
        const MeshData piece = makeQuad({-3.0f + 0.5f * i, 0.0f, 0.5f}, {0.5f, 0, 0}, {0, 0, -1.0f});
        const auto base = static_cast<std::uint32_t>(strip.vertices.size());
        strip.vertices.insert(strip.vertices.end(), piece.vertices.begin(), piece.vertices.end());
        for (auto index : piece.indices)
            strip.indices.push_back(base + index);
    }
    scene.meshes.push_back({"strip", strip});
    const PointLight light{.position = {0, 1, 0}, .intensity = 3};
    scene.lights.lights.push_back(light);
    const BakeResult result = bake(scene, smallBake(16, 64));
    EXPECT_EQ(result.packed.splitCount, 1);
    EXPECT_EQ(result.packed.charts.size(), 2u);
    EXPECT_EQ(result.stats.coveredTexels, 96u * 16u) << "every texel of the strip is baked once";
    EXPECT_EQ(result.packed.atlasCount, 1) << "the pieces of one mesh still share an atlas";
    double worst = 0.0;
    forEachCoveredTexel(result, [&](int a, int x, int y, int chart) {
        const glm::dvec3 p = texelCentreOnPlane(result, chart, x, y);
        const glm::dvec3 toLight = light.position - p;
        const double d = glm::length(toLight);
        const double want = light.intensity * (toLight.y / d) / (d * d);
        worst = std::max(worst,
                         std::abs(result.atlases[static_cast<std::size_t>(a)].irradiance.at(x, y, 0) - want) /
                             want);
    });
    EXPECT_LT(worst, 1e-5);
    EXPECT_EQ(checkBilinearFootprints(result).violations, 0u);
}

TEST(LightmapExtremes, OneTriangleLargerThanTheAtlasIsAnErrorNamingIt) {
    Scene scene;
    SceneMesh mesh{"huge", {}};
    addTriangle(mesh.geometry, {0, 0, 0}, {10, 0, 0}, {0, 0, -10});
    scene.meshes.push_back(mesh);
    const std::string message = errorOf(scene, smallBake(16, 64));
    EXPECT_NE(message.find("huge: triangle 0 needs"), std::string::npos) << message;
    EXPECT_NE(message.find("64 x 64 atlas"), std::string::npos) << message;
}

TEST(LightmapExtremes, AMeshWhoseChartsDoNotFitOneAtlasIsAnErrorNamingIt) {
    Scene scene;
    scene.meshes.push_back({"box", makeBox({0, 0, 0}, {2, 2, 2})}); // six 36-texel faces in a 48-texel atlas
    const std::string message = errorOf(scene, smallBake(16, 48));
    EXPECT_NE(message.find("box: its 6 charts do not fit in one 48 x 48 atlas"), std::string::npos)
        << message;
}

TEST(LightmapExtremes, NoLightGivesZeroEverywhere) {
    Scene scene = builtinScene("room");
    scene.lights = {};
    const BakeResult result = bake(scene, smallBake(4, 128));
    for (const Atlas& atlas : result.atlases)
        for (float value : atlas.irradiance.pixels)
            ASSERT_EQ(value, 0.0f);
    EXPECT_EQ(result.stats.shadowRays, 0u);
}

TEST(LightmapExtremes, ALightOnOrBelowTheSurfaceGivesNothingAndNoNan) {
    // Lights in the floor's plane (every direction to them is at 90 degrees to the normal, and at a texel
    // centre next to them the distance is almost zero) or just below it (behind the one-sided surface).
    // Stated result: zero everywhere, no NaN or infinity.
    Scene scene;
    scene.meshes.push_back(floorMesh(1.0f));
    scene.lights.lights.push_back(PointLight{.position = {1.0 / 16, 0, 1.0 / 16}, .intensity = 5});
    scene.lights.lights.push_back(SpotLight{.position = {0, 0, 0}, .direction = {0, -1, 0}, .intensity = 5});
    scene.lights.lights.push_back(PointLight{.position = {0.3, -0.01, 0.2}, .intensity = 5});
    const BakeResult result = bake(scene, smallBake(8, 64));
    EXPECT_TRUE(allFinite(result));
    for (float value : result.atlases[0].irradiance.pixels)
        EXPECT_EQ(value, 0.0f);
}

TEST(LightmapExtremes, ALightInsideAClosedBoxLightsNothingOutside) {
    // A point light inside a closed box standing just above the floor. Stated result: the floor is dark
    // everywhere (the box's walls and bottom are between it and the light), the box's faces are dark (their
    // fronts point outwards, away from the light), and nothing is NaN or infinite.
    Scene scene;
    scene.meshes.push_back(floorMesh(2.0f));
    scene.meshes.push_back({"box", makeBox({-0.5f, 0.01f, -0.5f}, {0.5f, 1.0f, 0.5f})});
    scene.lights.lights.push_back(PointLight{.position = {0.1, 0.5, 0.0}, .intensity = 5});
    const BakeResult result = bake(scene, smallBake(8, 128));
    EXPECT_TRUE(allFinite(result));
    for (float value : result.atlases[0].irradiance.pixels)
        EXPECT_EQ(value, 0.0f);
    EXPECT_GT(result.stats.shadowRays, 0u) << "the floor's rays were cast, and all blocked";
}

TEST(LightmapExtremes, TheBakeDoesNotDependOnTheThreadCount) {
    Scene scene = builtinScene("room");
    scene.lights.ambientOcclusion = {
        .samples = 8, .maxDistance = 2.0, .color = {1, 1, 1}, .irradiance = 0.3, .seed = 3};
    BakeOptions options = smallBake(4, 128);
    options.threads = 1;
    const BakeResult one = bake(scene, options);
    options.threads = 3;
    const BakeResult three = bake(scene, options);
    ASSERT_EQ(one.atlases.size(), three.atlases.size());
    for (std::size_t a = 0; a < one.atlases.size(); ++a)
        EXPECT_EQ(one.atlases[a].irradiance.pixels, three.atlases[a].irradiance.pixels);
    EXPECT_GT(one.stats.occlusionRays, 0u);
}

TEST(LightmapExtremes, BadOptionsAreErrors) {
    const Scene scene = builtinScene("plane-point");
    EXPECT_THROW(bake(scene, smallBake(0, 64)), Error);
    EXPECT_THROW(bake(scene, smallBake(16, 4)), Error);
    EXPECT_THROW(bake(scene, smallBake(16, 64, -1)), Error);
    EXPECT_THROW(builtinScene("no-such-scene"), Error);
}

} // namespace
} // namespace texgraph::lightmap
