#include "bake/texel_raster.hpp"

#include "bake/triangle_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace texgraph::lightmap {
namespace {

double cross2(const glm::dvec2& a, const glm::dvec2& b) {
    return a.x * b.y - a.y * b.x;
}

// The vertex normals' interpolation, unless it is missing (zero), not finite or faces away from the face.
glm::dvec3 shadingNormal(const MeshData& mesh, std::uint32_t triangle, const glm::dvec3& weights,
                         const glm::dvec3& faceNormal) {
    glm::dvec3 sum(0.0);
    for (int corner = 0; corner < 3; ++corner)
        sum += weights[corner] * glm::dvec3(mesh.vertices[mesh.indices[3 * triangle + corner]].normal);
    const double length = glm::length(sum);
    if (!(length > 1e-6) || !std::isfinite(length)) return faceNormal;
    const glm::dvec3 normal = sum / length;
    return glm::dot(normal, faceNormal) > 0.0 ? normal : faceNormal;
}

void cover(Atlas& atlas, int x, int y, int chart) {
    const std::size_t texel = static_cast<std::size_t>(y) * static_cast<std::size_t>(atlas.size()) + x;
    atlas.owner[texel] = chart;
    atlas.kind[texel] = TexelKind::Covered;
    atlas.dilationRing[texel] = 0;
}

} // namespace

std::vector<TexelSample> rasterizeCharts(const Scene& scene, const PackedCharts& packed,
                                         std::vector<Atlas>& atlases, std::size_t& fallbacks) {
    std::vector<TexelSample> samples;
    for (std::size_t c = 0; c < packed.charts.size(); ++c) {
        const Chart& chart = packed.charts[c];
        const ChartPlacement& placement = packed.placements[c];
        const MeshData& mesh = scene.meshes[static_cast<std::size_t>(chart.mesh)].geometry;
        Atlas& atlas = atlases[static_cast<std::size_t>(placement.atlas)];
        const std::size_t before = samples.size();
        for (std::uint32_t t : chart.triangles) {
            const TriangleGeometry g = triangleGeometry(mesh, t);
            glm::dvec2 a[3];
            for (int corner = 0; corner < 3; ++corner)
                a[corner] = placement.atlasFromPlane(chart.project(g.p[corner]));
            const glm::dvec2 e1 = a[1] - a[0], e2 = a[2] - a[0];
            const double denominator = cross2(e1, e2);
            if (denominator == 0.0) continue;
            const glm::dvec2 lo = glm::min(a[0], glm::min(a[1], a[2])),
                             hi = glm::max(a[0], glm::max(a[1], a[2]));
            // Texel centres (i + 0.5) in the bounding box, and never outside the chart's own rectangle.
            const int x0 = std::max(placement.rectMin.x, static_cast<int>(std::floor(lo.x - 0.5)));
            const int y0 = std::max(placement.rectMin.y, static_cast<int>(std::floor(lo.y - 0.5)));
            const int x1 = std::min(placement.rectMin.x + placement.rectSize.x - 1,
                                    static_cast<int>(std::ceil(hi.x - 0.5)));
            const int y1 = std::min(placement.rectMin.y + placement.rectSize.y - 1,
                                    static_cast<int>(std::ceil(hi.y - 0.5)));
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) {
                    const std::size_t texel = static_cast<std::size_t>(y) * atlas.size() + x;
                    if (atlas.owner[texel] >= 0) continue; // on an edge shared with a triangle already done
                    const glm::dvec2 r = glm::dvec2(x + 0.5, y + 0.5) - a[0];
                    const double w1 = cross2(r, e2) / denominator, w2 = cross2(e1, r) / denominator;
                    const double w0 = 1.0 - w1 - w2;
                    constexpr double inside = -1e-9; // centres on an edge count, once
                    if (w0 < inside || w1 < inside || w2 < inside) continue;
                    const glm::dvec3 weights(w0, w1, w2);
                    TexelSample sample;
                    sample.position = w0 * g.p[0] + w1 * g.p[1] + w2 * g.p[2];
                    sample.geometricNormal = g.normal;
                    sample.normal = shadingNormal(mesh, t, weights, g.normal);
                    sample.atlas = placement.atlas;
                    sample.x = x;
                    sample.y = y;
                    samples.push_back(sample);
                    cover(atlas, x, y, static_cast<int>(c));
                }
        }
        if (samples.size() > before || chart.triangles.empty()) continue;
        // A sliver between texel centres: bake one texel at its largest triangle's centroid.
        std::uint32_t largest = chart.triangles.front();
        double largestArea = -1.0;
        for (std::uint32_t t : chart.triangles)
            if (const double area = triangleGeometry(mesh, t).area; area > largestArea) {
                largestArea = area;
                largest = t;
            }
        const TriangleGeometry g = triangleGeometry(mesh, largest);
        const glm::dvec3 centroid = (g.p[0] + g.p[1] + g.p[2]) / 3.0;
        const glm::dvec2 at = placement.atlasFromPlane(chart.project(centroid));
        TexelSample sample;
        sample.position = centroid;
        sample.geometricNormal = g.normal;
        sample.normal = shadingNormal(mesh, largest, glm::dvec3(1.0 / 3.0), g.normal);
        sample.atlas = placement.atlas;
        sample.x = std::clamp(static_cast<int>(std::floor(at.x)), placement.rectMin.x,
                              placement.rectMin.x + placement.rectSize.x - 1);
        sample.y = std::clamp(static_cast<int>(std::floor(at.y)), placement.rectMin.y,
                              placement.rectMin.y + placement.rectSize.y - 1);
        samples.push_back(sample);
        cover(atlas, sample.x, sample.y, static_cast<int>(c));
        ++fallbacks;
    }
    return samples;
}

} // namespace texgraph::lightmap
