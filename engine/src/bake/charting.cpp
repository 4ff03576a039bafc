// Growing charts: from the largest uncharted triangle across shared edges to neighbours that face within
// the crease angle of the triangle they border and the plane angle of the chart's normal, and whose
// projection overlaps none of the chart's triangles; then small charts merge into their neighbours.
#include "bake/chart_grid.hpp"
#include "bake/chart_merging.hpp"
#include "bake/triangle_geometry.hpp"
#include "texgraph/error.hpp"
#include "texgraph/lightmap_chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>
#include <string>
#include <unordered_map>

namespace texgraph::lightmap {
namespace {

// Positions shared exactly count as one corner, whatever the index: glTF files duplicate vertices at UV and
// normal seams, and two triangles across such a seam are still connected.
std::vector<std::uint32_t> weldPositions(const MeshData& mesh) {
    std::map<std::array<float, 3>, std::uint32_t> ids;
    std::vector<std::uint32_t> weld(mesh.vertices.size());
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        const glm::vec3& p = mesh.vertices[v].position;
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) { // NaN breaks the ordering
            weld[v] = static_cast<std::uint32_t>(mesh.vertices.size() + v);
            continue;
        }
        weld[v] = ids.try_emplace({p.x, p.y, p.z}, static_cast<std::uint32_t>(ids.size())).first->second;
    }
    return weld;
}

// For every triangle, the triangles sharing one of its edges.
std::vector<std::vector<std::uint32_t>> edgeNeighbours(const MeshData& mesh) {
    const std::vector<std::uint32_t> weld = weldPositions(mesh);
    const std::uint32_t count = triangleCount(mesh);
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> edges;
    auto edgeKey = [&](std::uint32_t t, int corner) {
        std::uint64_t a = weld[mesh.indices[3 * t + corner]],
                      b = weld[mesh.indices[3 * t + (corner + 1) % 3]];
        if (a > b) std::swap(a, b);
        return (a << 32) | b;
    };
    for (std::uint32_t t = 0; t < count; ++t)
        for (int corner = 0; corner < 3; ++corner)
            edges[edgeKey(t, corner)].push_back(t);
    std::vector<std::vector<std::uint32_t>> neighbours(count);
    for (std::uint32_t t = 0; t < count; ++t)
        for (int corner = 0; corner < 3; ++corner)
            for (std::uint32_t other : edges[edgeKey(t, corner)])
                if (other != t) neighbours[t].push_back(other);
    return neighbours;
}

// Any unit vector perpendicular to `normal`.
glm::dvec3 perpendicular(const glm::dvec3& normal) {
    const glm::dvec3 axis = std::abs(normal.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(axis, normal));
}

class ChartGrower {
public:
    ChartGrower(const MeshData& mesh, const std::vector<TriangleGeometry>& triangles,
                const std::vector<std::vector<std::uint32_t>>& neighbours, double cosCrease, double cosPlane)
        : mesh_(mesh), triangles_(triangles), neighbours_(neighbours), cosCrease_(cosCrease),
          cosPlane_(cosPlane), chartOf_(triangles.size(), -1), rejectedBy_(triangles.size(), -1) {}

    bool charted(std::uint32_t t) const { return chartOf_[t] >= 0; }

    Chart grow(std::uint32_t seed, int meshIndex, int chartIndex) {
        Chart first = growAbout(seed, triangles_[seed].normal, meshIndex, chartIndex);
        // Centring the plane: the area-weighted mean normal of what grew leaves the plane angle the most
        // room on every side, so growing again about it reaches further where the seed sat at the edge
        // of what was left (on a cylinder, charts of 90 degrees of arc instead of 45). The larger wins.
        glm::dvec3 mean(0.0);
        for (std::uint32_t t : first.triangles)
            mean += triangles_[t].area * triangles_[t].normal;
        const double length = glm::length(mean);
        if (first.triangles.size() < 2 || !(length > 0.0)) return first;
        const glm::dvec3 centred = mean / length;
        if (glm::dot(centred, first.normal) > 1.0 - 1e-12) return first;
        const double firstArea = area(first);
        release(first);
        Chart second = growAbout(seed, centred, meshIndex, chartIndex);
        if (area(second) >= firstArea) return second;
        release(second);
        return growAbout(seed, triangles_[seed].normal, meshIndex, chartIndex);
    }

private:
    double area(const Chart& chart) const {
        double sum = 0.0;
        for (std::uint32_t t : chart.triangles)
            sum += triangles_[t].area;
        return sum;
    }
    void release(const Chart& chart) {
        for (std::uint32_t t : chart.triangles)
            chartOf_[t] = -1;
    }

    // Grows a chart from `seed` projected along `normal` (the seed joins whatever its angle to it).
    Chart growAbout(std::uint32_t seed, const glm::dvec3& normal, int meshIndex, int chartIndex) {
        const int trial = ++trials_;
        Chart chart;
        chart.mesh = meshIndex;
        chart.normal = normal;
        chart.origin = triangles_[seed].p[0];
        chart.axisU = perpendicular(chart.normal);
        chart.axisV = glm::cross(chart.normal, chart.axisU);
        glm::dvec2 seedCorners[3];
        project(chart, seed, seedCorners);
        const glm::dvec2 seedSize = glm::max(seedCorners[0], glm::max(seedCorners[1], seedCorners[2])) -
                                    glm::min(seedCorners[0], glm::min(seedCorners[1], seedCorners[2]));
        const double scale = std::max(seedSize.x, seedSize.y);
        ChartGrid grid(scale);
        // Overlaps smaller than this are rounding in shared edges, not folds.
        const double tolerance = 1e-6 * scale;
        projected_.clear();

        std::deque<std::uint32_t> queue{seed};
        add(chart, grid, seed, chartIndex, seedCorners);
        std::vector<std::uint32_t> nearby;
        while (!queue.empty()) {
            const std::uint32_t t = queue.front();
            queue.pop_front();
            for (std::uint32_t candidate : neighbours_[t]) {
                if (charted(candidate) || rejectedBy_[candidate] == trial ||
                    !triangles_[candidate].valid)
                    continue;
                const glm::dvec3& normal = triangles_[candidate].normal;
                if (glm::dot(normal, triangles_[t].normal) < cosCrease_ ||
                    glm::dot(normal, chart.normal) < cosPlane_)
                    continue;
                glm::dvec2 corners[3];
                project(chart, candidate, corners);
                grid.candidates(corners, nearby);
                const bool overlaps = std::any_of(nearby.begin(), nearby.end(), [&](std::uint32_t local) {
                    return trianglesOverlap2d(corners, projected_[local].data(), tolerance);
                });
                if (overlaps) {
                    rejectedBy_[candidate] = trial; // it folds over this chart: another chart takes it
                    continue;
                }
                add(chart, grid, candidate, chartIndex, corners);
                queue.push_back(candidate);
            }
        }
        fitChartRectangle(chart, mesh_);
        return chart;
    }

    void project(const Chart& chart, std::uint32_t t, glm::dvec2 corners[3]) const {
        for (int corner = 0; corner < 3; ++corner)
            corners[corner] = chart.project(triangles_[t].p[corner]);
    }
    void add(Chart& chart, ChartGrid& grid, std::uint32_t t, int chartIndex, const glm::dvec2 corners[3]) {
        chartOf_[t] = chartIndex;
        chart.triangles.push_back(t);
        grid.insert(corners, static_cast<std::uint32_t>(projected_.size()));
        projected_.push_back({corners[0], corners[1], corners[2]});
    }

    const MeshData& mesh_;
    const std::vector<TriangleGeometry>& triangles_;
    const std::vector<std::vector<std::uint32_t>>& neighbours_;
    double cosCrease_, cosPlane_;
    std::vector<int> chartOf_;
    std::vector<int> rejectedBy_; // the growth trial that found the triangle folding over its chart
    int trials_ = 0;
    std::vector<std::array<glm::dvec2, 3>> projected_; // the current chart's triangles, in grid order
};

} // namespace

MeshCharts buildCharts(const MeshData& mesh, int meshIndex, const ChartingOptions& options) {
    auto checkAngle = [](double degrees, const char* what) {
        if (!(degrees >= 0.0 && degrees <= 89.0))
            throw Error(std::string(what) + " must be in [0, 89] degrees, got " + std::to_string(degrees));
    };
    checkAngle(options.maxAngleDegrees, "chart angle");
    checkAngle(options.maxPlaneAngleDegrees, "chart plane angle");
    checkAngle(options.maxMergeAngleDegrees, "chart merge angle");
    if (!(options.smallChartSide >= 0.0 && std::isfinite(options.smallChartSide)))
        throw Error("small chart side must be a finite number >= 0, got " +
                    std::to_string(options.smallChartSide));
    const std::uint32_t count = triangleCount(mesh);
    std::vector<TriangleGeometry> triangles(count);
    MeshCharts result;
    std::vector<std::uint32_t> order;
    for (std::uint32_t t = 0; t < count; ++t) {
        triangles[t] = triangleGeometry(mesh, t);
        if (triangles[t].valid)
            order.push_back(t);
        else
            result.skippedTriangles.push_back(t);
    }
    // Largest first: a big triangle's normal is the most reliable plane for its neighbours.
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return triangles[a].area > triangles[b].area; });
    const auto neighbours = edgeNeighbours(mesh);
    // A little slack so that exactly co-planar triangles join at an angle of 0.
    auto cosine = [](double degrees) { return std::cos(degrees * (3.14159265358979323846 / 180.0)) - 1e-9; };
    const double cosPlane = cosine(options.maxPlaneAngleDegrees);
    ChartGrower grower(mesh, triangles, neighbours, cosine(options.maxAngleDegrees), cosPlane);
    for (std::uint32_t seed : order)
        if (!grower.charted(seed))
            result.charts.push_back(grower.grow(seed, meshIndex, static_cast<int>(result.charts.size())));
    if (options.smallChartSide > 0.0)
        mergeSmallCharts(mesh, triangles, neighbours, cosine(options.maxMergeAngleDegrees),
                         options.smallChartSide, result.charts);
    return result;
}

} // namespace texgraph::lightmap
