#include "chart_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace texbake {

namespace lm = texgraph::lightmap;

namespace {

// The singular values of the 2 x 2 map taking the triangle's own plane coordinates to the chart's, from
// its Gram matrix J^T J = [[a, b], [b, c]]: sigma^2 = (a + c) / 2 -+ sqrt(((a - c) / 2)^2 + b^2).
std::pair<double, double> singularValues(const glm::dmat2& map) {
    const glm::dmat2 gram = glm::transpose(map) * map;
    const double mean = 0.5 * (gram[0][0] + gram[1][1]);
    const double half = 0.5 * (gram[0][0] - gram[1][1]);
    const double root = std::sqrt(half * half + gram[0][1] * gram[0][1]);
    return {std::sqrt(std::max(0.0, mean - root)), std::sqrt(mean + root)};
}

} // namespace

ChartStretch chartStretch(const lm::Scene& scene, const lm::PackedCharts& packed) {
    ChartStretch result;
    result.charts = packed.charts.size();
    double area = 0.0, weighted = 0.0;
    for (const lm::Chart& chart : packed.charts) {
        const texgraph::MeshData& mesh = scene.meshes.at(static_cast<std::size_t>(chart.mesh)).geometry;
        for (const std::uint32_t t : chart.triangles) {
            glm::dvec3 p[3];
            for (int k = 0; k < 3; ++k)
                p[k] = glm::dvec3(mesh.vertices[mesh.indices[3 * t + k]].position);
            const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
            const glm::dvec3 n = glm::cross(e1, e2);
            const double twiceArea = glm::length(n);
            if (!(twiceArea > 1e-20) || !std::isfinite(twiceArea)) continue; // not charted anyway
            // The triangle in a frame of its own plane: x along e1, y perpendicular to it.
            const glm::dvec3 x = glm::normalize(e1), y = glm::cross(n / twiceArea, x);
            const glm::dmat2 own(glm::dvec2(glm::dot(e1, x), 0.0),
                                 glm::dvec2(glm::dot(e2, x), glm::dot(e2, y)));
            const glm::dmat2 plane(chart.project(p[1]) - chart.project(p[0]),
                                   chart.project(p[2]) - chart.project(p[0]));
            // The larger is 1: a projection never stretches, it only compresses.
            const double smaller = singularValues(plane * glm::inverse(own)).first;
            result.smallest = std::min(result.smallest, smaller);
            area += twiceArea;
            weighted += twiceArea * smaller;
        }
    }
    if (area > 0.0) result.areaWeighted = weighted / area;
    return result;
}

std::string chartReport(const ChartStretch& stretch, double texelsPerUnit) {
    std::ostringstream text;
    text << stretch.charts << (stretch.charts == 1 ? " chart" : " charts")
         << "; stretch: smallest singular value " << stretch.smallest << " (area-weighted mean "
         << stretch.areaWeighted << "); " << texelsPerUnit
         << " texels per unit in the charts' planes, at least " << texelsPerUnit * stretch.smallest
         << " on the surface";
    return text.str();
}

} // namespace texbake
