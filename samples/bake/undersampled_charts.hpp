// Charts that receive too few texels for a useful bake: fewer than 4 x 4 covered texels. Their light is one
// or two texels stretched over the whole chart (or, for a sliver, the value at its largest triangle's
// centroid), which a user should hear of, with the texel density that would give every such chart 4 x 4.
#pragma once

#include "texgraph/lightmap_bake.hpp"
#include "texgraph/lightmap_scene.hpp"

#include <string>
#include <vector>

namespace texbake {

inline constexpr int kUsefulChartTexels = 4; // along each axis

// One line per mesh with such charts: "mesh \"Bottle\": 698 of 700 charts get fewer than 4 x 4 texels (the
// thinnest is 0.0004 units across); --texels-per-unit 10000 would give each 4 x 4", and where that is
// more than 64 times `texelsPerUnit` (the density baked at), that such slivers need merging instead.
// Empty when no chart is undersampled.
std::vector<std::string> undersampledChartWarnings(const texgraph::lightmap::Scene& scene,
                                                   const texgraph::lightmap::BakeResult& result,
                                                   double texelsPerUnit);

} // namespace texbake
