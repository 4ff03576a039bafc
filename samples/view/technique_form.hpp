// texgraph-view's --form multitexture|multipass: the scene drawn through the pass graph, each material's
// technique (in the look asked for) compiled to a plan, and what --explain says about them.
#pragma once

#include "options.hpp"
#include "texgraph/gpu/scene_technique_renderer.hpp"

#include <optional>
#include <string>

namespace texview {

// The form and intermediate asked for.
texgraph::SceneForm sceneFormOf(const Options& o);
// The shading, debug view and exposure asked for.
texgraph::ViewSettings settingsOf(const Options& o);

// How the scene's materials become techniques: the look, light maps on or off, the environment classic
// shading reflects, and the technique files --technique applies (read now: a bad file fails with its JSON
// path before the device is touched; an unknown material with the scene's material names).
texgraph::MaterialTechniqueOptions loweringOf(const Options& o, const texgraph::ViewScene& scene,
                                              const texgraph::TextureSource& environment);

// Every technique: its primitives, what its lowering could not express, and its plan.
std::string explainTechniques(const texgraph::ViewScene& scene,
                              const texgraph::SceneTechniqueRenderer& renderer,
                              const std::vector<texgraph::Plan>& plans);

} // namespace texview
