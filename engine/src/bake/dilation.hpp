// Filling the rest of each chart's rectangle from its covered texels, ring by ring: each ring's texels take
// the mean of their already-filled 8-neighbours. A chart never reads outside its own rectangle, so its
// padding holds its own values and a bilinear lookup near its edge never mixes in a neighbour's light.
#pragma once

#include "texgraph/lightmap_bake.hpp"

#include <cstddef>
#include <vector>

namespace texgraph::lightmap {

// Returns the number of texels filled.
std::size_t dilateCharts(const PackedCharts& packed, std::vector<Atlas>& atlases);

} // namespace texgraph::lightmap
