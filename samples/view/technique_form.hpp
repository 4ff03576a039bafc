// texgraph-view's --form multitexture|multipass: the scene drawn through the pass graph, each material's
// technique compiled to a plan, and what --explain says about them.
#pragma once

#include "options.hpp"
#include "texgraph/gpu/scene_technique_renderer.hpp"

#include <optional>
#include <string>

namespace texview {

// The form asked for; none for --form shader (the viewer's own shader), except that the lightmap debug view
// is the pass graph's (MULTITEXTURE unless a form is asked). Throws texgraph::Error for settings only the
// viewer's shader draws (classic shading, its debug views).
std::optional<texgraph::SceneForm> sceneFormOf(const Options& o);

// How the scene's materials become techniques: light maps on or off, the lightmap debug view, and the
// technique files --technique applies (read now: a bad file fails with its JSON path before the device is
// touched; an unknown material with the scene's material names).
texgraph::MaterialTechniqueOptions loweringOf(const Options& o, const texgraph::ViewScene& scene);

// Every technique: its primitives, what its lowering could not express, and its plan.
std::string explainTechniques(const texgraph::ViewScene& scene,
                              const texgraph::SceneTechniqueRenderer& renderer,
                              const std::vector<texgraph::Plan>& plans);

} // namespace texview
