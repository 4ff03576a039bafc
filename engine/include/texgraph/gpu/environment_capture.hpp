// Environment maps rendered from a scene: the lecture's "render the world six times" from the object's
// centre, each cube face as the image plane, with the object itself left out ("the object will not reflect
// itself"); and probes, maps captured at several points and blended for an object between them.
#pragma once

#include "texgraph/gpu/gpu_environment.hpp"
#include "texgraph/gpu/technique_renderer.hpp"

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace texgraph {

// One object of a scene: a technique as lowered, and the meshes it draws.
struct SceneObject {
    std::string name;
    const Technique* technique = nullptr;
    const Plan* plan = nullptr;
    std::vector<TechniqueDraw> draws;
    std::filesystem::path baseDir; // where the technique's files resolve
};

// Draws every object of `scene` into `output` under `frame` (the first clears it, as the frame says; the
// rest draw over it).
void renderScene(TechniqueRenderer& renderer, std::span<const SceneObject> scene, const TechniqueFrame& frame,
                 const RenderTarget& output);

// Renders `scene` six times from `center` into the faces of `cube` (a CUBE GpuEnvironment), with every object
// but `leftOut` (by address; null leaves nothing out). The frame gives the light, the clear colour (what
// directions that see nothing show) and the map that reflective objects in the scene read, which must not
// be `cube` itself (a map cannot be read while it is drawn: pass the previous frame's).
void captureEnvironment(TechniqueRenderer& renderer, std::span<const SceneObject> scene,
                        const SceneObject* leftOut, const TechniqueFrame& frame, const glm::vec3& center,
                        const GpuEnvironment& cube);

// Which of `probes` a map at `position` is blended from, and with what weights: the `count` nearest, by
// inverse distance (two probes on a line: linear interpolation between them); a probe at the position
// itself takes all the weight. The weights sum to 1.
struct ProbeWeights {
    std::vector<std::size_t> probes;
    std::vector<float> weights;
};
ProbeWeights probeWeights(std::span<const glm::vec3> probes, const glm::vec3& position,
                          std::size_t count = 2);

} // namespace texgraph
