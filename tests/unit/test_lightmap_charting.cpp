// Choosing the mapping: co-planar connected triangles form one chart, a cube six, the angle threshold
// decides what joins, a surface whose projection would fold over itself is split, every triangle is in
// exactly one chart, and packed rectangles neither overlap nor leave the atlas.
#include "lightmap_test_support.hpp"
#include "texgraph/error.hpp"
#include "texgraph/lightmap_chart.hpp"
#include "texgraph/lightmap_pack.hpp"

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>
#include <set>

namespace texgraph::lightmap {
namespace {

using namespace testing;

// Checks that every valid triangle is in exactly one chart and that no two triangles of a chart overlap in
// the chart's projection.
void expectPartitionWithoutOverlap(const MeshData& mesh, const MeshCharts& charts) {
    std::vector<int> seen(mesh.indices.size() / 3, 0);
    for (const Chart& chart : charts.charts) {
        std::vector<std::array<glm::dvec2, 3>> projected;
        for (std::uint32_t t : chart.triangles) {
            ++seen[t];
            std::array<glm::dvec2, 3> corners;
            for (int k = 0; k < 3; ++k)
                corners[static_cast<std::size_t>(k)] =
                    chart.project(glm::dvec3(mesh.vertices[mesh.indices[3 * t + k]].position));
            projected.push_back(corners);
        }
        for (std::size_t i = 0; i < projected.size(); ++i)
            for (std::size_t j = i + 1; j < projected.size(); ++j)
                ASSERT_FALSE(trianglesOverlap2d(projected[i].data(), projected[j].data(), 1e-9))
                    << "triangles " << chart.triangles[i] << " and " << chart.triangles[j] << " overlap";
    }
    for (std::uint32_t t : charts.skippedTriangles)
        ++seen[t];
    for (std::size_t t = 0; t < seen.size(); ++t)
        EXPECT_EQ(seen[t], 1) << "triangle " << t;
}

TEST(LightmapCharting, CoplanarConnectedTrianglesFormOneChart) {
    const MeshData grid = makeQuad({0, 0, 0}, {3, 0, 0}, {0, 2, 0}, 4);
    const MeshCharts charts = buildCharts(grid, 0);
    ASSERT_EQ(charts.charts.size(), 1u);
    EXPECT_EQ(charts.charts[0].triangles.size(), 32u);
    EXPECT_NEAR(charts.charts[0].extent().x, 3.0, 1e-9) << "the tightest rectangle, wider than tall";
    EXPECT_NEAR(charts.charts[0].extent().y, 2.0, 1e-9);
    expectPartitionWithoutOverlap(grid, charts);
}

TEST(LightmapCharting, CubeGivesSixChartsWithTheFaceNormals) {
    for (double angle : {10.0, 45.0, 89.0}) {
        const MeshData cube = makeBox({-1, -1, -1}, {1, 1, 1});
        const MeshCharts charts = buildCharts(cube, 0, {.maxAngleDegrees = angle});
        ASSERT_EQ(charts.charts.size(), 6u) << angle;
        std::set<std::array<int, 3>> normals;
        for (const Chart& chart : charts.charts) {
            EXPECT_EQ(chart.triangles.size(), 2u);
            normals.insert({int(std::lround(chart.normal.x)), int(std::lround(chart.normal.y)),
                            int(std::lround(chart.normal.z))});
            EXPECT_NEAR(glm::length(glm::cross(chart.axisU, chart.axisV) - chart.normal), 0.0, 1e-12)
                << "right-handed";
        }
        EXPECT_EQ(normals.size(), 6u);
        expectPartitionWithoutOverlap(cube, charts);
    }
}

TEST(LightmapCharting, CubeWithSharedCornersIsSplitIntoTwentyFourVertices) {
    // Eight corners shared by three faces each: every face is its own chart, so each corner is split in
    // three.
    MeshData cube;
    for (int i = 0; i < 8; ++i) {
        Vertex v;
        v.position = {i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f};
        v.normal = glm::vec3(0.0f);
        cube.vertices.push_back(v);
    }
    cube.indices = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                    2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
    Scene scene;
    scene.meshes.push_back({"cube", cube});
    const BakeResult result = bake(scene, smallBake(8, 64));
    EXPECT_EQ(result.packed.charts.size(), 6u);
    EXPECT_EQ(result.meshes[0].geometry.vertices.size(), 24u);
    EXPECT_EQ(result.meshes[0].geometry.indices.size(), cube.indices.size());
    for (std::size_t i = 0; i < cube.indices.size(); ++i) // the same triangles, corner for corner
        EXPECT_EQ(result.meshes[0].sourceVertex[result.meshes[0].geometry.indices[i]], cube.indices[i]);
}

// Two quads meeting at `degrees` along the x axis.
MeshData hinge(double degrees) {
    const float c = static_cast<float>(std::cos(glm::radians(degrees))),
                s = static_cast<float>(std::sin(glm::radians(degrees)));
    MeshData mesh = makeQuad({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    const MeshData second = makeQuad({0, 1, 0}, {1, 0, 0}, {0, c, s});
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), second.vertices.begin(), second.vertices.end());
    for (auto index : second.indices)
        mesh.indices.push_back(base + index);
    return mesh;
}

TEST(LightmapCharting, TheAngleThresholdDecidesWhatJoins) {
    EXPECT_EQ(buildCharts(hinge(5.0), 0, {.maxAngleDegrees = 10.0}).charts.size(), 1u);
    EXPECT_EQ(buildCharts(hinge(5.0), 0, {.maxAngleDegrees = 3.0}).charts.size(), 2u);
    EXPECT_EQ(buildCharts(hinge(0.0), 0, {.maxAngleDegrees = 0.0}).charts.size(), 1u)
        << "exactly flat joins at 0";
    EXPECT_EQ(buildCharts(hinge(30.0), 0, {.maxAngleDegrees = 10.0}).charts.size(), 2u);
    EXPECT_THROW(buildCharts(hinge(5.0), 0, {.maxAngleDegrees = 90.0}), Error);
}

TEST(LightmapCharting, ASpiralRampThatWouldOverlapItselfIsSplit) {
    // An annulus rising slowly for one and a half turns: every normal is within a few degrees of +y and the
    // triangles are connected, but projected onto the floor the second turn covers the first.
    MeshData ramp;
    constexpr int segments = 48;
    for (int i = 0; i <= segments; ++i) {
        const double angle = 3.0 * glm::pi<double>() * i / segments;
        for (double radius : {1.0, 2.0}) {
            Vertex v;
            v.position = glm::vec3(radius * std::cos(angle), 0.02 * i, -radius * std::sin(angle));
            ramp.vertices.push_back(v);
        }
    }
    for (std::uint32_t i = 0; i < segments; ++i) {
        const std::uint32_t a = 2 * i, b = a + 1, c = a + 2, d = a + 3;
        ramp.indices.insert(ramp.indices.end(), {a, b, d, a, d, c});
    }
    const MeshCharts charts = buildCharts(ramp, 0, {.maxAngleDegrees = 10.0});
    EXPECT_GE(charts.charts.size(), 2u);
    expectPartitionWithoutOverlap(ramp, charts);
}

TEST(LightmapCharting, TheRectangleFollowsARotatedChart) {
    // A square turned 30 degrees in its plane fits a rectangle of its own size, not its axis-aligned box.
    const glm::vec3 u(std::cos(0.5236f), std::sin(0.5236f), 0.0f), v(-u.y, u.x, 0.0f);
    const MeshCharts charts = buildCharts(makeQuad({0, 0, 0}, 2.0f * u, 2.0f * v), 0);
    ASSERT_EQ(charts.charts.size(), 1u);
    EXPECT_NEAR(charts.charts[0].extent().x, 2.0, 1e-6);
    EXPECT_NEAR(charts.charts[0].extent().y, 2.0, 1e-6);
}

TEST(LightmapCharting, TriangleOverlapIgnoresSharedEdgesAndCorners) {
    const glm::dvec2 a[3] = {{0, 0}, {1, 0}, {0, 1}};
    const glm::dvec2 sharedEdge[3] = {{1, 0}, {1, 1}, {0, 1}};
    const glm::dvec2 sharedCorner[3] = {{1, 0}, {2, 0}, {2, 1}};
    const glm::dvec2 crossing[3] = {{0.2, 0.2}, {1.2, 0.2}, {0.2, 1.2}};
    const glm::dvec2 inside[3] = {{0.1, 0.1}, {0.3, 0.1}, {0.1, 0.3}};
    const glm::dvec2 apart[3] = {{2, 2}, {3, 2}, {2, 3}};
    EXPECT_FALSE(trianglesOverlap2d(a, sharedEdge, 1e-9));
    EXPECT_FALSE(trianglesOverlap2d(a, sharedCorner, 1e-9));
    EXPECT_TRUE(trianglesOverlap2d(a, crossing, 1e-9));
    EXPECT_TRUE(trianglesOverlap2d(a, inside, 1e-9));
    EXPECT_TRUE(trianglesOverlap2d(inside, a, 1e-9));
    EXPECT_FALSE(trianglesOverlap2d(a, apart, 1e-9));
}

TEST(LightmapPacking, RectanglesStayInTheAtlasAndApartByThePadding) {
    const Scene scene = builtinScene("room");
    for (int padding : {0, 3}) {
        const BakeResult result = bake(scene, smallBake(8, 128, padding));
        const auto& placements = result.packed.placements;
        for (std::size_t i = 0; i < placements.size(); ++i) {
            const auto& a = placements[i];
            EXPECT_GE(a.rectMin.x, 0);
            EXPECT_GE(a.rectMin.y, 0);
            EXPECT_LE(a.rectMin.x + a.rectSize.x, 128);
            EXPECT_LE(a.rectMin.y + a.rectSize.y, 128);
            for (std::size_t j = i + 1; j < placements.size(); ++j) {
                const auto& b = placements[j];
                if (a.atlas != b.atlas) continue;
                const bool disjoint =
                    a.rectMin.x + a.rectSize.x <= b.rectMin.x || b.rectMin.x + b.rectSize.x <= a.rectMin.x ||
                    a.rectMin.y + a.rectSize.y <= b.rectMin.y || b.rectMin.y + b.rectSize.y <= a.rectMin.y;
                EXPECT_TRUE(disjoint) << "charts " << i << " and " << j;
            }
        }
        // All of a mesh's charts share its atlas, and uv1 stays inside [0, 1].
        for (std::size_t c = 0; c < result.packed.charts.size(); ++c)
            EXPECT_EQ(placements[c].atlas,
                      result.packed.meshAtlas[static_cast<std::size_t>(result.packed.charts[c].mesh)]);
        for (const BakedMesh& mesh : result.meshes)
            for (const Vertex& v : mesh.geometry.vertices) {
                EXPECT_GE(v.uv1.x, 0.0f);
                EXPECT_LE(v.uv1.x, 1.0f);
                EXPECT_GE(v.uv1.y, 0.0f);
                EXPECT_LE(v.uv1.y, 1.0f);
            }
    }
}

TEST(LightmapPacking, ChartsOfOneMeshStartANewAtlasWhenTheCurrentIsFull) {
    Scene scene;
    for (int i = 0; i < 3; ++i) {
        SceneMesh mesh = floorMesh(1.0f);
        mesh.name = "floor " + std::to_string(i);
        for (Vertex& v : mesh.geometry.vertices)
            v.position.x += 3.0f * static_cast<float>(i);
        scene.meshes.push_back(mesh);
    }
    // Each floor is 2 m: 32 texels + 1.5 + padding 2 -> a 36-texel rectangle; a 48-texel atlas holds one.
    const BakeResult result = bake(scene, smallBake(16, 48));
    EXPECT_EQ(result.packed.atlasCount, 3);
    EXPECT_EQ(result.packed.meshAtlas, (std::vector<int>{0, 1, 2}));
}

} // namespace
} // namespace texgraph::lightmap
