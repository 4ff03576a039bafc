// Generates the vertex and fragment shader of one plan pass: only the stages, texture units, texgen modes and
// primary-colour terms that pass uses. Combine functions and operands come from the combine table.
#pragma once

#include "texgraph/plan.hpp"
#include "texgraph/technique.hpp"

#include <string>
#include <vector>

namespace texgraph {

// A stage whose uniforms (texture matrix, constant, texgen planes) and texture the pass uses.
struct StageSlot {
    std::string chain; // "main" or an extra pass's name
    int stage = 0;
    bool operator==(const StageSlot&) const = default;
};

struct GeneratedPass {
    std::string vertexSource;
    std::string fragmentSource;
    std::vector<StageSlot> slots; // uniform slot i of the pass block
    std::vector<int> unitSlots; // sampler binding kFirstUnitBinding + j samples slots[unitSlots[j]]'s texture
    std::vector<TargetId> reads; // binding kFirstUnitBinding + units + j: this target, read at the fragment
    // Slots whose texture matrix was the identity and is generated away: a frame must keep it so.
    std::vector<int> identityMatrixSlots;
    bool readsBumpMap = false; // binding kFirstUnitBinding + units + reads: the technique's bump map
    // Displacement by tessellation: both sources non-empty, and the height at the binding after the bump map.
    std::string tessControlSource;
    std::string tessEvaluationSource;
    bool readsDisplacementMap = false;
    // METALLIC_ROUGHNESS: the frame's prefiltered cube and albedo table at the two bindings after all others.
    bool readsImageLighting = false;
    // The vertex inputs read (locations of gpu_mesh.hpp's vertexLayout).
    std::vector<std::uint32_t> vertexLocations;
    std::string key; // what the shaders depend on, in words: equal keys, equal shaders
};

GeneratedPass generatePass(const Technique& technique, const Plan& plan, const PlanPass& pass);

// The stage list of a chain ("main" or an extra pass).
const std::vector<Stage>& chainStages(const Technique& technique, const std::string& chain);
PrimaryColor chainPrimary(const Technique& technique, const std::string& chain);
// The alpha test and blending that apply where a chain meets the output: a FRAMEBUFFER pass's own, else the
// technique's.
const AlphaTest& chainAlphaTest(const Technique& technique, const std::string& chain);
const Blending& chainBlending(const Technique& technique, const std::string& chain);
// Whether `texture` is a cube-map pass's result (sampled through a samplerCube unit by direction).
bool readsCubeMap(const Technique& technique, const TextureSource& texture);

} // namespace texgraph
