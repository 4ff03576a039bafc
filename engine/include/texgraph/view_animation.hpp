// What moves in a glTF scene, as plain data: the node hierarchy with each node's rest transform, the
// animations (keyframes of translation, rotation, scale and morph weights, interpolated as glTF 2.0's
// appendix C says), skins (joints and inverse bind matrices) and the per-vertex data a skinned or morphed
// primitive is posed from. texgraph/view_scene.hpp's ViewScene holds these; poseViewScene (there) applies
// them at a time.
#pragma once

#include "texgraph/mesh.hpp"

#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace texgraph {

struct ViewNode {
    std::string name;
    int parent = -1;
    // The rest transform: `matrix` where the file gives one (glTF forbids animating such a node), else
    // translation, rotation and scale.
    std::optional<glm::dmat4> matrix;
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
    glm::dvec3 scale{1.0};
    std::vector<float> weights; // the morph weights of its mesh at rest (the node's, else the mesh's)
    int camera = -1;            // index into ViewScene::cameras; -1: none
    glm::dmat4 world{1.0};      // under the current pose
};

enum class AnimationPath { Translation, Rotation, Scale, Weights };
enum class Interpolation { Linear, Step, CubicSpline };

struct AnimationSampler {
    std::vector<float> times; // strictly increasing seconds
    // Per key, `width` floats (3 for translation and scale, 4 for a rotation's x, y, z, w, the morph target
    // count for weights); CUBICSPLINE keys hold in-tangent, value and out-tangent, 3 x width floats.
    std::vector<float> values;
    int width = 0;
    Interpolation interpolation = Interpolation::Linear;
};

struct AnimationChannel {
    int sampler = 0;
    int node = 0;
    AnimationPath path = AnimationPath::Translation;
};

struct ViewAnimation {
    std::string name;
    std::vector<AnimationSampler> samplers;
    std::vector<AnimationChannel> channels;
    float start = 0.0f, end = 0.0f; // the first and last key time of any sampler
};

struct ViewSkin {
    std::string name;
    std::vector<int> joints;             // node indices
    std::vector<glm::dmat4> inverseBind; // per joint (identity where the file gives none)
};

// A morph target's displacements, per vertex of the file's accessor; an attribute it does not move is empty.
struct MorphTarget {
    std::vector<glm::vec3> position, normal, tangent;
};

// What posing a skinned or morphed primitive reads. Vertices are the file's (an accessor's elements);
// `source` maps each vertex of the drawn mesh to one of them (the mesh unrolls strips and splits vertices
// for flat normals).
struct PrimitiveDeformation {
    std::vector<std::uint32_t> source;
    std::vector<Vertex> rest;          // the drawn mesh's vertices as loaded (with generated tangents)
    int skin = -1;                     // index into ViewScene::skins; -1: not skinned
    int influencesPerVertex = 0;       // 4 per JOINTS_n / WEIGHTS_n pair
    std::vector<std::uint16_t> joints; // per file vertex, influencesPerVertex joint indices into the skin
    std::vector<float> weights;        // and their weights
    std::vector<MorphTarget> targets;
};

// Sampled at `seconds` (clamped to the sampler's first and last keys): the sampler's value, width floats;
// rotations come back normalized.
std::vector<float> sampleAnimation(const AnimationSampler& sampler, double seconds, AnimationPath path);

} // namespace texgraph
