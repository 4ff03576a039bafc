// Choosing a mapping (the lecture's "Choosing a Mapping"): triangles that are near co-planar, connected and
// do not overlap when projected onto a plane form a chart; each chart is projected orthographically onto its
// plane, so that light-map texels map to roughly square, undistorted pieces of the surface.
#pragma once

#include "texgraph/mesh.hpp"

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace texgraph::lightmap {

struct ChartingOptions {
    // A triangle joins a chart across an edge when its normal is within this angle of the normal of the
    // chart's triangle on the other side of the edge: a crease sharper than this ends a chart, a smooth
    // surface does not. Must be in [0, 89].
    double maxAngleDegrees = 30.0;
    // ... and within this angle of the chart's plane (the normal of its first, largest triangle), which
    // bounds the distortion: the orthographic projection shortens no direction of a triangle at angle θ to
    // less than cos θ of its length (the smaller singular value of its map; 1 along the plane), so a chart
    // at 45° keeps at least 0.71 of the texel density in every direction. Must be in [0, 89].
    double maxPlaneAngleDegrees = 45.0;
    // When > 0 (world units), a chart whose area is less than smallChartSide² is merged into a
    // neighbouring chart (one it shares an edge with) if each of its triangles is within
    // maxMergeAngleDegrees of that chart's plane and its projection overlaps none of that chart's triangles:
    // creases do not stop a merge, the distortion bound does (cos 60° = 0.5 for these few texels). A
    // sliver, narrower than smallChartSide / 4, merges at any angle below 87°: it moves on the surface by
    // less than its width. bake sets smallChartSide to 4 texels when it is 0.
    double smallChartSide = 0.0;
    double maxMergeAngleDegrees = 60.0; // must be in [0, 89]
};

// One chart: its triangles and the plane they are projected onto. A point p of the chart has plane
// coordinates (dot(p - origin, axisU), dot(p - origin, axisV)); (axisU, axisV, normal) is right-handed, and
// axisU is chosen so that the chart's bounding rectangle is as small as possible and at least as wide as
// it is tall.
struct Chart {
    int mesh = 0;
    std::vector<std::uint32_t> triangles; // triangle numbers (index / 3) in the mesh
    glm::dvec3 origin{0.0};
    glm::dvec3 axisU{1.0, 0.0, 0.0};
    glm::dvec3 axisV{0.0, 1.0, 0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0};
    glm::dvec2 min{0.0}; // bounding rectangle of the projected triangles, in plane coordinates (world units)
    glm::dvec2 max{0.0};

    glm::dvec2 project(const glm::dvec3& point) const {
        return {glm::dot(point - origin, axisU), glm::dot(point - origin, axisV)};
    }
    glm::dvec3 pointOnPlane(const glm::dvec2& plane) const {
        return origin + plane.x * axisU + plane.y * axisV;
    }
    glm::dvec2 extent() const { return max - min; }
};

struct MeshCharts {
    std::vector<Chart> charts;
    // Triangles with (near) zero area or non-finite positions: they have no normal and cover no surface,
    // so they are in no chart and get no texels; their vertices get uv1 = (0, 0).
    std::vector<std::uint32_t> skippedTriangles;
};

// Groups `mesh`'s triangles into charts by growing each chart from the largest triangle not yet charted
// across shared edges (positions shared exactly, whether or not the index is), adding a neighbour when its
// normal is within both angles of ChartingOptions and its projection overlaps none of the chart's
// triangles; a triangle left out starts a chart of its own later. Small charts are then merged into their
// neighbours (smallChartSide). Every charted triangle is in exactly one chart.
MeshCharts buildCharts(const MeshData& mesh, int meshIndex, const ChartingOptions& options = {});

// Whether the interiors of two triangles in the plane intersect (touching edges and corners do not count;
// `tolerance` is in the triangles' units).
bool trianglesOverlap2d(const glm::dvec2 a[3], const glm::dvec2 b[3], double tolerance);

// Sets the chart's axes and rectangle for its current triangles, keeping its normal: the rotation of the
// axes about the normal with the smallest bounding rectangle (one of the convex hull's edge directions).
void fitChartRectangle(Chart& chart, const MeshData& mesh);

// Splits a chart into two along the longer side of its rectangle at the median triangle centroid; both
// halves keep the plane and get their own rectangles. A chart of one triangle cannot be split (returns
// false).
bool splitChart(const Chart& chart, const MeshData& mesh, Chart& first, Chart& second);

} // namespace texgraph::lightmap
