// Merging small charts into their neighbours: growing stops at creases and at the plane angle, which on
// finely tessellated or noisy surfaces leaves slivers too thin for a texel; each is given to a neighbouring
// chart when the distortion bound still holds and nothing folds.
#pragma once

#include "bake/triangle_geometry.hpp"
#include "texgraph/lightmap_chart.hpp"

#include <cstdint>
#include <vector>

namespace texgraph::lightmap {

// `neighbours[t]` are the triangles sharing an edge with t. Charts that absorb others get their rectangle
// refitted; charts given away are removed, the rest keep their order.
void mergeSmallCharts(const MeshData& mesh, const std::vector<TriangleGeometry>& triangles,
                      const std::vector<std::vector<std::uint32_t>>& neighbours, double cosMerge,
                      double smallChartSide, std::vector<Chart>& charts);

} // namespace texgraph::lightmap
