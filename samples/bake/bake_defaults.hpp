// What texgraph-bake bakes at when the user does not say, chosen from the scene so that a model of any size
// gets a usable light map:
// - the density: about kTexelBudget texels over the scene's whole surface (a 256 x 256 map's worth), so a
//   20 cm bottle and an 8 m room both get a few texels per centimetre of detail that matters to them;
// - the atlas: the smallest square, in steps of 16 texels up to 8192, that holds every chart unsplit in one
//   atlas as packCharts packs them; 8192 where even that does not, and the bake then splits or refuses as
//   packCharts says.
#pragma once

#include "texgraph/lightmap_bake.hpp"
#include "texgraph/lightmap_scene.hpp"

namespace texbake {

inline constexpr double kTexelBudget = 65536.0;
inline constexpr int kAtlasStep = 16, kLargestChosenAtlas = 8192;

// Texels per unit that give the scene's surface (the area of its valid triangles) kTexelBudget texels;
// 16 for a scene without area.
double chosenTexelsPerUnit(const texgraph::lightmap::Scene& scene);
int chosenAtlasSize(const texgraph::lightmap::Scene& scene, const texgraph::lightmap::BakeOptions& options);

} // namespace texbake
