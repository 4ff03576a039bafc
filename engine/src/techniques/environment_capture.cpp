#include "texgraph/gpu/environment_capture.hpp"

#include "texgraph/error.hpp"

#include <algorithm>
#include <numeric>

namespace texgraph {

void renderScene(TechniqueRenderer& renderer, std::span<const SceneObject> scene, const TechniqueFrame& frame,
                 const RenderTarget& output) {
    TechniqueFrame objectFrame = frame;
    for (const SceneObject& object : scene) {
        if (!object.technique || !object.plan)
            throw Error("scene object \"" + object.name + "\": no technique");
        renderer.render(*object.plan, *object.technique, object.draws, objectFrame, output, nullptr,
                        object.baseDir);
        objectFrame.clearOutput = false;
    }
    if (scene.empty() && frame.clearOutput)
        throw Error("renderScene: an empty scene (nothing would clear the output)");
}

void captureEnvironment(TechniqueRenderer& renderer, std::span<const SceneObject> scene,
                        const SceneObject* leftOut, const TechniqueFrame& frame, const glm::vec3& center,
                        const GpuEnvironment& cube) {
    if (cube.kind() != EnvironmentMapKind::Cube)
        throw Error("captureEnvironment: scenes are captured into CUBE maps (convert them afterwards)");
    if (frame.sceneEnvironment) {
        const EnvironmentView drawn = cube.view();
        for (const vk::ImageView layer : frame.sceneEnvironment->layers)
            if (layer == drawn.layers.front())
                throw Error(
                    "captureEnvironment: the scene reads the map being captured; pass the previous one");
    }
    std::vector<SceneObject> seen;
    for (const SceneObject& object : scene)
        if (&object != leftOut) seen.push_back(object);
    if (seen.empty()) throw Error("captureEnvironment: the scene has nothing but the object left out");
    for (int face = 0; face < 6; ++face) {
        TechniqueFrame faceFrame = frame;
        faceFrame.clearOutput = true;
        faceFrame.cubeFace = CubeFaceCamera{.face = face, .center = center};
        renderScene(renderer, seen, faceFrame, cube.target());
    }
}

ProbeWeights probeWeights(std::span<const glm::vec3> probes, const glm::vec3& position, std::size_t count) {
    if (probes.empty()) throw Error("probeWeights: no probes");
    std::vector<std::size_t> order(probes.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    auto distance = [&](std::size_t i) { return glm::length(glm::dvec3(probes[i]) - glm::dvec3(position)); };
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return distance(a) < distance(b); });
    order.resize(std::clamp<std::size_t>(count, 1, probes.size()));
    ProbeWeights result;
    if (distance(order.front()) < 1e-6) {
        result.probes = {order.front()};
        result.weights = {1.0f};
        return result;
    }
    double total = 0.0;
    for (const std::size_t i : order)
        total += 1.0 / distance(i);
    for (const std::size_t i : order) {
        result.probes.push_back(i);
        result.weights.push_back(static_cast<float>((1.0 / distance(i)) / total));
    }
    return result;
}

} // namespace texgraph
