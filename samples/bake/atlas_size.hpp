// The atlas size texgraph-bake bakes at when --atlas-size is not given: the smallest power of two, from 64
// to 8192 texels, at which the scene's charts fit unsplit in one atlas (as packCharts packs them), so that a
// small scene is not baked into a mostly empty atlas. 8192 where even that does not hold them: the bake
// then splits or refuses as packCharts says.
#pragma once

#include "texgraph/lightmap_bake.hpp"
#include "texgraph/lightmap_scene.hpp"

namespace texbake {

inline constexpr int kSmallestChosenAtlas = 64, kLargestChosenAtlas = 8192;

int chosenAtlasSize(const texgraph::lightmap::Scene& scene, const texgraph::lightmap::BakeOptions& options);

} // namespace texbake
