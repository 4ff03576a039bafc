// What the light-map tests share: small scenes, a texel's surface point by the inverse of its chart's
// projection (computed here from the public placement, independently of the baker's rasterizer), and the
// bilinear-footprint check.
#pragma once

#include "texgraph/lightmap_bake.hpp"
#include "texgraph/lightmap_scene.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace texgraph::lightmap::testing {

// A square floor of half-size `half` at y = 0, facing +y, split into `divisions`^2 quads.
inline SceneMesh floorMesh(float half, int divisions = 1) {
    return {"floor",
            makeQuad({-half, 0.0f, half}, {2.0f * half, 0.0f, 0.0f}, {0.0f, 0.0f, -2.0f * half}, divisions)};
}

inline BakeOptions smallBake(double texelsPerUnit, int atlasSize, int padding = 2) {
    BakeOptions options;
    options.packing = {.texelsPerUnit = texelsPerUnit, .atlasSize = atlasSize, .padding = padding};
    return options;
}

// The world point a texel centre maps to: atlas -> chart plane -> (for a planar chart) the surface.
inline glm::dvec3 texelCentreOnPlane(const BakeResult& result, int chart, int x, int y) {
    const auto& placement = result.packed.placements[static_cast<std::size_t>(chart)];
    return result.packed.charts[static_cast<std::size_t>(chart)].pointOnPlane(
        placement.planeFromAtlas({x + 0.5, y + 0.5}));
}

// Calls `visit(atlasIndex, x, y, chart)` for every Covered texel.
inline void forEachCoveredTexel(const BakeResult& result,
                                const std::function<void(int, int, int, int)>& visit) {
    for (std::size_t a = 0; a < result.atlases.size(); ++a) {
        const Atlas& atlas = result.atlases[a];
        for (int y = 0; y < atlas.size(); ++y)
            for (int x = 0; x < atlas.size(); ++x) {
                const std::size_t texel = static_cast<std::size_t>(y) * atlas.size() + x;
                if (atlas.kind[texel] == TexelKind::Covered)
                    visit(static_cast<int>(a), x, y, atlas.owner[texel]);
            }
    }
}

inline bool allFinite(const BakeResult& result) {
    for (const Atlas& atlas : result.atlases)
        for (float value : atlas.irradiance.pixels)
            if (!std::isfinite(value)) return false;
    return true;
}

struct FootprintCheck {
    std::size_t points = 0;     // surface points looked up
    std::size_t violations = 0; // lookups that touched a texel not owned by the point's chart
    std::string first;          // a description of the first violation
};

// For points spread over every charted triangle (corners, edges and interior), the 2 x 2 texels that a
// bilinear lookup at its interpolated uv1 reads (with clamp-to-edge) must all belong to the triangle's chart
// (covered by it or dilated from it).
inline FootprintCheck checkBilinearFootprints(const BakeResult& result, int steps = 12) {
    FootprintCheck check;
    for (std::size_t c = 0; c < result.packed.charts.size(); ++c) {
        const Chart& chart = result.packed.charts[c];
        const BakedMesh& baked = result.meshes[static_cast<std::size_t>(chart.mesh)];
        const Atlas& atlas = result.atlases[static_cast<std::size_t>(baked.atlas)];
        const double size = atlas.size();
        for (std::uint32_t t : chart.triangles) {
            glm::dvec2 uv[3];
            for (int k = 0; k < 3; ++k)
                uv[k] = glm::dvec2(baked.geometry.vertices[baked.geometry.indices[3 * t + k]].uv1);
            for (int i = 0; i <= steps; ++i)
                for (int j = 0; i + j <= steps; ++j) {
                    const double b1 = static_cast<double>(i) / steps, b2 = static_cast<double>(j) / steps;
                    const glm::dvec2 at = ((1.0 - b1 - b2) * uv[0] + b1 * uv[1] + b2 * uv[2]) * size;
                    const int x0 = static_cast<int>(std::floor(at.x - 0.5)),
                              y0 = static_cast<int>(std::floor(at.y - 0.5));
                    ++check.points;
                    for (int dy = 0; dy <= 1; ++dy)
                        for (int dx = 0; dx <= 1; ++dx) {
                            const int x = std::clamp(x0 + dx, 0, atlas.size() - 1);
                            const int y = std::clamp(y0 + dy, 0, atlas.size() - 1);
                            const std::size_t texel = static_cast<std::size_t>(y) * atlas.size() + x;
                            if (atlas.owner[texel] == static_cast<int>(c) &&
                                atlas.kind[texel] != TexelKind::Empty)
                                continue;
                            if (check.violations++ == 0)
                                check.first = "chart " + std::to_string(c) + " triangle " +
                                              std::to_string(t) + " reads texel (" + std::to_string(x) +
                                              ", " + std::to_string(y) + ") owned by " +
                                              std::to_string(atlas.owner[texel]);
                        }
                }
        }
    }
    return check;
}

} // namespace texgraph::lightmap::testing
