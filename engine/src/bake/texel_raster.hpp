// From texels to surface points: the inverse of each chart's projection. A texel centre is taken from
// atlas coordinates to the chart's plane, and from the plane along the chart's normal onto the chart
// triangle whose projection contains it; barycentric coordinates in the projection are exactly that point.
#pragma once

#include "texgraph/lightmap_bake.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace texgraph::lightmap {

struct TexelSample {
    glm::dvec3 position{0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0};          // interpolated vertex normal, else the face's
    glm::dvec3 geometricNormal{0.0, 0.0, 1.0}; // the triangle's face normal
    int atlas = 0;
    int x = 0, y = 0;
};

// Marks every texel whose centre lies in one of its chart's triangles as Covered (owner, ring 0) in
// `atlases` (already sized) and returns one sample per such texel. A chart that covers no texel centre gets
// one sample at the centroid of its largest triangle, in the texel holding it (counted in `fallbacks`).
std::vector<TexelSample> rasterizeCharts(const Scene& scene, const PackedCharts& packed,
                                         std::vector<Atlas>& atlases, std::size_t& fallbacks);

} // namespace texgraph::lightmap
