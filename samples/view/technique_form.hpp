// texgraph-view's --form multitexture|multipass: the scene drawn through the pass graph, each material's
// technique compiled to a plan, and what --explain says about them.
#pragma once

#include "options.hpp"
#include "texgraph/gpu/scene_technique_renderer.hpp"

#include <optional>
#include <string>

namespace texview {

// The form asked for; none for --form shader (the viewer's own shader). Throws texgraph::Error for settings
// only that shader draws (classic shading, debug views).
std::optional<texgraph::SceneForm> sceneFormOf(const Options& o);

// Every technique: its primitives, what its lowering could not express, and its plan.
std::string explainTechniques(const texgraph::ViewScene& scene,
                              const texgraph::SceneTechniqueRenderer& renderer,
                              const std::vector<texgraph::Plan>& plans);

} // namespace texview
