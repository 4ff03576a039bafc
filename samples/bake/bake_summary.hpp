// What texgraph-bake prints once a bake is done: the charts and the atlas use, the texels and rays, the
// indirect light's samples and measured noise, the time of each stage, the charts' stretch.
#pragma once

#include "texgraph/lightmap_bake.hpp"
#include "texgraph/lightmap_scene.hpp"

#include <ostream>
#include <string>

namespace texbake {

void printSummary(std::ostream& out, const std::string& stem, const texgraph::lightmap::Scene& scene,
                  const texgraph::lightmap::BakeOptions& options,
                  const texgraph::lightmap::BakeResult& result);

} // namespace texbake
