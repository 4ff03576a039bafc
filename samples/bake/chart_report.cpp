#include "chart_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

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
    std::vector<std::pair<double, double>> byStretch; // (smaller singular value, twice the area)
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
            byStretch.emplace_back(smaller, twiceArea);
        }
    }
    if (area > 0.0) result.areaWeighted = weighted / area;
    std::sort(byStretch.begin(), byStretch.end());
    double below = 0.0;
    for (const auto& [smaller, twiceArea] : byStretch) {
        below += twiceArea;
        result.percentile1 = smaller;
        if (below >= 0.01 * area) break;
    }
    return result;
}

std::string chartReport(const ChartStretch& stretch, double texelsPerUnit) {
    std::ostringstream text;
    text << stretch.charts << (stretch.charts == 1 ? " chart" : " charts")
         << "; stretch: smallest singular value " << stretch.smallest << " (99 % of the area at least "
         << stretch.percentile1 << ", area-weighted mean " << stretch.areaWeighted << "); " << texelsPerUnit
         << " texels per unit in the charts' planes, at least " << texelsPerUnit * stretch.percentile1
         << " on 99 % of the surface";
    return text.str();
}

AtlasUse atlasUse(const lm::BakeResult& result) {
    AtlasUse use;
    double texels = 0.0, footprint = 0.0, covered = 0.0;
    for (const lm::Atlas& atlas : result.atlases) {
        texels += static_cast<double>(atlas.owner.size());
        for (const int ring : atlas.dilationRing) {
            footprint += ring == 0 || ring == 1 ? 1.0 : 0.0;
            covered += ring == 0 ? 1.0 : 0.0;
        }
    }
    if (texels > 0.0) use = {result.packed.coverage, footprint / texels, covered / texels};
    return use;
}

} // namespace texbake
