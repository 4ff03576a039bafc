// Charts users would keep: a smooth surface grows into a few charts bounded by the plane angle (the
// stretch bound), a crease stops growth, small charts merge into a neighbour within the merge angle, and
// slivers thinner than a texel merge across any crease they do not fold over.
#include "texgraph/error.hpp"
#include "texgraph/lightmap_chart.hpp"
#include "texgraph/lightmap_scene.hpp"

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

namespace texgraph::lightmap {
namespace {

// An open cylinder of radius 1 and height 2 about the y axis, `segments` around, facing outward.
MeshData cylinder(int segments, int rings) {
    MeshData mesh;
    for (int j = 0; j <= rings; ++j)
        for (int i = 0; i <= segments; ++i) {
            const float angle = glm::two_pi<float>() * static_cast<float>(i % segments) / segments;
            Vertex v;
            v.position = {std::cos(angle), 2.0f * static_cast<float>(j) / rings, -std::sin(angle)};
            v.normal = {std::cos(angle), 0.0f, -std::sin(angle)};
            mesh.vertices.push_back(v);
        }
    const auto row = static_cast<std::uint32_t>(segments + 1);
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(rings); ++j)
        for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(segments); ++i) {
            const std::uint32_t a = j * row + i, b = a + 1, c = a + row, d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
        }
    return mesh;
}

// A 1 x 1 quad in the z = 0 plane with a second one, `width` deep, along its top edge, bent by `degrees`
// towards +z.
MeshData quadWithFlap(double degrees, float width) {
    const float c = static_cast<float>(std::cos(glm::radians(degrees))),
                s = static_cast<float>(std::sin(glm::radians(degrees)));
    MeshData mesh = makeQuad({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    const MeshData flap = makeQuad({0, 1, 0}, {1, 0, 0}, {0, width * c, width * s});
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), flap.vertices.begin(), flap.vertices.end());
    for (auto index : flap.indices)
        mesh.indices.push_back(base + index);
    return mesh;
}

double cosToChart(const MeshData& mesh, const Chart& chart, std::uint32_t t) {
    const glm::dvec3 p0(mesh.vertices[mesh.indices[3 * t]].position),
        p1(mesh.vertices[mesh.indices[3 * t + 1]].position),
        p2(mesh.vertices[mesh.indices[3 * t + 2]].position);
    return glm::dot(glm::normalize(glm::cross(p1 - p0, p2 - p0)), chart.normal);
}

TEST(LightmapChartGrowth, ASmoothCylinderIsAFewChartsWithinThePlaneAngle) {
    // 5.6 degrees between neighbours: under the crease angle, so only the 45-degree plane angle ends a
    // chart. 90 degrees of arc per chart would be four; the seam and the first chart's placement allow a
    // fifth. Before charts grew across smooth edges, the 10-degree limit to the first normal made 19.
    const MeshData mesh = cylinder(64, 4);
    const MeshCharts charts = buildCharts(mesh, 0);
    EXPECT_GE(charts.charts.size(), 4u);
    EXPECT_LE(charts.charts.size(), 5u);
    for (const Chart& chart : charts.charts)
        for (std::uint32_t t : chart.triangles)
            EXPECT_GE(cosToChart(mesh, chart, t), std::cos(glm::radians(45.0)) - 1e-9) << "triangle " << t;
    // A tighter plane angle means more charts and less stretch.
    EXPECT_GT(buildCharts(mesh, 0, {.maxPlaneAngleDegrees = 20.0}).charts.size(), 8u);
}

TEST(LightmapChartGrowth, ACreaseStopsGrowthButASmallChartMergesWithinTheMergeAngle) {
    // A 0.2-deep flap at 50 degrees: beyond the 30-degree crease angle, so growth leaves it a chart of its
    // own; its area 0.2 is below 0.5², so with smallChartSide 0.5 it merges (50 < 60 degrees). It is no
    // sliver: 0.2 is more than a quarter of 0.5.
    const MeshData flap = quadWithFlap(50.0, 0.2f);
    EXPECT_EQ(buildCharts(flap, 0).charts.size(), 2u);
    EXPECT_EQ(buildCharts(flap, 0, {.smallChartSide = 0.5}).charts.size(), 1u);
    // At 70 degrees the merge would stretch it below cos 60 = 0.5: it stays apart.
    EXPECT_EQ(buildCharts(quadWithFlap(70.0, 0.2f), 0, {.smallChartSide = 0.5}).charts.size(), 2u);
    // A large flap is no small chart, whatever its angle.
    EXPECT_EQ(buildCharts(quadWithFlap(50.0, 1.0f), 0, {.smallChartSide = 0.5}).charts.size(), 2u);
}

TEST(LightmapChartGrowth, ASliverMergesAcrossAnyCreaseItDoesNotFoldOver) {
    // A 0.01-deep bevel at 80 degrees is narrower than a quarter of smallChartSide 0.5: it joins the quad.
    EXPECT_EQ(buildCharts(quadWithFlap(80.0, 0.01f), 0, {.smallChartSide = 0.5}).charts.size(), 1u);
    // Bent back over the quad (135 degrees) it would fold onto it in the quad's plane, and faces away:
    // it stays a chart of its own.
    EXPECT_EQ(buildCharts(quadWithFlap(135.0, 0.01f), 0, {.smallChartSide = 0.5}).charts.size(), 2u);
}

TEST(LightmapChartGrowth, BadAnglesAndSidesAreRefused) {
    const MeshData mesh = quadWithFlap(10.0, 1.0f);
    EXPECT_THROW(buildCharts(mesh, 0, {.maxPlaneAngleDegrees = 90.0}), Error);
    EXPECT_THROW(buildCharts(mesh, 0, {.maxMergeAngleDegrees = -1.0}), Error);
    EXPECT_THROW(buildCharts(mesh, 0, {.smallChartSide = -1.0}), Error);
    EXPECT_THROW(buildCharts(mesh, 0, {.smallChartSide = std::nan("")}), Error);
}

} // namespace
} // namespace texgraph::lightmap
