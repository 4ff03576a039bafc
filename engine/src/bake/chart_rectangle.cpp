// A chart's axes on its plane. The smallest rectangle around a convex polygon has a side along one of its
// edges (Freeman and Shapira), so trying the convex hull's edge directions finds the tightest fit: less of
// the atlas is spent on texels no triangle covers.
#include "bake/triangle_geometry.hpp"
#include "texgraph/lightmap_chart.hpp"

#include <algorithm>
#include <limits>

namespace texgraph::lightmap {
namespace {

double crossZ(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Andrew's monotone chain; counter-clockwise, without collinear points.
std::vector<glm::dvec2> convexHull(std::vector<glm::dvec2> points) {
    std::sort(points.begin(), points.end(), [](const glm::dvec2& a, const glm::dvec2& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    points.erase(std::unique(points.begin(), points.end()), points.end());
    if (points.size() < 3) return points;
    std::vector<glm::dvec2> hull(2 * points.size());
    std::size_t k = 0;
    for (const auto& p : points) {
        while (k >= 2 && crossZ(hull[k - 2], hull[k - 1], p) <= 0.0)
            --k;
        hull[k++] = p;
    }
    for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && crossZ(hull[k - 2], hull[k - 1], points[i]) <= 0.0)
            --k;
        hull[k++] = points[i];
    }
    hull.resize(k - 1);
    return hull;
}

std::vector<glm::dvec3> chartCorners(const Chart& chart, const MeshData& mesh) {
    std::vector<glm::dvec3> corners;
    corners.reserve(chart.triangles.size() * 3);
    for (std::uint32_t t : chart.triangles)
        for (int corner = 0; corner < 3; ++corner)
            corners.emplace_back(
                mesh.vertices[mesh.indices[3 * static_cast<std::size_t>(t) + corner]].position);
    return corners;
}

void setBounds(Chart& chart, const std::vector<glm::dvec3>& corners) {
    chart.min = glm::dvec2(std::numeric_limits<double>::max());
    chart.max = glm::dvec2(std::numeric_limits<double>::lowest());
    for (const auto& p : corners) {
        const glm::dvec2 q = chart.project(p);
        chart.min = glm::min(chart.min, q);
        chart.max = glm::max(chart.max, q);
    }
}

} // namespace

void fitChartRectangle(Chart& chart, const MeshData& mesh) {
    const std::vector<glm::dvec3> corners = chartCorners(chart, mesh);
    std::vector<glm::dvec2> projected;
    projected.reserve(corners.size());
    for (const auto& p : corners)
        projected.push_back(chart.project(p));
    const std::vector<glm::dvec2> hull = convexHull(projected);

    glm::dvec2 best(1.0, 0.0);
    double bestArea = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const glm::dvec2 edge = hull[(i + 1) % hull.size()] - hull[i];
        const double length = glm::length(edge);
        if (!(length > 0.0)) continue;
        const glm::dvec2 u = edge / length, v(-u.y, u.x);
        glm::dvec2 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
        for (const auto& p : hull) {
            const glm::dvec2 q(glm::dot(p, u), glm::dot(p, v));
            lo = glm::min(lo, q);
            hi = glm::max(hi, q);
        }
        const double area = (hi.x - lo.x) * (hi.y - lo.y);
        if (area < bestArea * (1.0 - 1e-12)) { // ties keep the first: the same input, the same axes
            bestArea = area;
            best = u;
        }
    }
    const glm::dvec3 axisU = glm::normalize(best.x * chart.axisU + best.y * chart.axisV);
    chart.axisU = axisU;
    chart.axisV = glm::cross(chart.normal, axisU);
    setBounds(chart, corners);
    // Wider than tall: shelves pack such rectangles with less waste. (V, -U, N) is still right-handed.
    if (chart.extent().y > chart.extent().x) {
        const glm::dvec3 oldU = chart.axisU;
        chart.axisU = chart.axisV;
        chart.axisV = -oldU;
        setBounds(chart, corners);
    }
}

bool splitChart(const Chart& chart, const MeshData& mesh, Chart& first, Chart& second) {
    if (chart.triangles.size() < 2) return false;
    // Rectangles are at least as wide as they are tall, so the long side is axisU.
    std::vector<std::pair<double, std::uint32_t>> byCentroid;
    for (std::uint32_t t : chart.triangles) {
        const TriangleGeometry g = triangleGeometry(mesh, t);
        byCentroid.emplace_back(chart.project((g.p[0] + g.p[1] + g.p[2]) / 3.0).x, t);
    }
    std::sort(byCentroid.begin(), byCentroid.end());
    first = chart;
    second = chart;
    first.triangles.clear();
    second.triangles.clear();
    const std::size_t half = byCentroid.size() / 2;
    for (std::size_t i = 0; i < byCentroid.size(); ++i)
        (i < half ? first : second).triangles.push_back(byCentroid[i].second);
    fitChartRectangle(first, mesh);
    fitChartRectangle(second, mesh);
    return true;
}

} // namespace texgraph::lightmap
