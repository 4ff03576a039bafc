// The moving parts of a glTF file read and checked: nodes with their rest transforms, skins, animations.
#include "gltf/gltf_accessor.hpp"
#include "gltf/gltf_view_parts.hpp"
#include "texgraph/error.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <numeric>

namespace texgraph {
namespace {

std::string at(const char* array, std::size_t index) {
    return std::string(array) + "[" + std::to_string(index) + "]";
}

int depthOf(const std::vector<ViewNode>& nodes, int node) {
    int depth = 0;
    for (int at = nodes[static_cast<std::size_t>(node)].parent; at >= 0;
         at = nodes[static_cast<std::size_t>(at)].parent)
        ++depth; // the hierarchy has been checked acyclic
    return depth;
}

int targetCount(const tinygltf::Model& model, int node) {
    const int mesh = model.nodes[static_cast<std::size_t>(node)].mesh;
    if (mesh < 0 || mesh >= static_cast<int>(model.meshes.size())) return 0;
    const auto& primitives = model.meshes[static_cast<std::size_t>(mesh)].primitives;
    return primitives.empty() ? 0 : static_cast<int>(primitives.front().targets.size());
}

} // namespace

std::vector<ViewNode> viewNodes(const tinygltf::Model& model, std::vector<int>& order) {
    std::vector<ViewNode> nodes(model.nodes.size());
    for (std::size_t n = 0; n < model.nodes.size(); ++n) {
        const tinygltf::Node& source = model.nodes[n];
        ViewNode& node = nodes[n];
        node.name = source.name;
        if (source.matrix.size() == 16) node.matrix = glm::make_mat4(source.matrix.data());
        if (source.translation.size() == 3)
            node.translation =
                glm::dvec3(source.translation[0], source.translation[1], source.translation[2]);
        if (source.rotation.size() == 4) // glTF stores (x, y, z, w); glm's constructor takes w first
            node.rotation =
                glm::dquat(source.rotation[3], source.rotation[0], source.rotation[1], source.rotation[2]);
        if (source.scale.size() == 3)
            node.scale = glm::dvec3(source.scale[0], source.scale[1], source.scale[2]);
        const std::vector<double>* weights = &source.weights;
        if (weights->empty() && source.mesh >= 0 && source.mesh < static_cast<int>(model.meshes.size()))
            weights = &model.meshes[static_cast<std::size_t>(source.mesh)].weights;
        node.weights.assign(weights->begin(), weights->end());
        for (int child : source.children)
            nodes[static_cast<std::size_t>(child)].parent = static_cast<int>(n);
    }
    order.resize(nodes.size());
    std::iota(order.begin(), order.end(), 0);
    std::vector<int> depth(nodes.size());
    for (std::size_t n = 0; n < nodes.size(); ++n)
        depth[n] = depthOf(nodes, static_cast<int>(n));
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return depth[static_cast<std::size_t>(a)] < depth[static_cast<std::size_t>(b)];
    });
    return nodes;
}

std::vector<ViewSkin> viewSkins(const tinygltf::Model& model, const std::string& source) {
    std::vector<ViewSkin> skins;
    for (std::size_t s = 0; s < model.skins.size(); ++s) {
        const tinygltf::Skin& file = model.skins[s];
        const std::string path = source + ": " + at("skins", s);
        ViewSkin skin{.name = file.name, .joints = file.joints, .inverseBind = {}};
        if (skin.joints.empty()) throw Error(path + ".joints: a skin needs at least one joint");
        for (std::size_t j = 0; j < skin.joints.size(); ++j)
            if (skin.joints[j] < 0 || skin.joints[j] >= static_cast<int>(model.nodes.size()))
                throw Error(path + ".joints[" + std::to_string(j) + "]: node " +
                            std::to_string(skin.joints[j]) + " does not exist");
        skin.inverseBind.assign(skin.joints.size(), glm::dmat4(1.0));
        if (file.inverseBindMatrices >= 0) {
            const std::vector<float> values = readFloats(model, file.inverseBindMatrices, AccessorUse::Matrix,
                                                         16, path + ".inverseBindMatrices");
            if (values.size() != 16 * skin.joints.size())
                throw Error(path + ".inverseBindMatrices: " + std::to_string(values.size() / 16) +
                            " matrices for " + std::to_string(skin.joints.size()) + " joints");
            for (std::size_t j = 0; j < skin.joints.size(); ++j)
                skin.inverseBind[j] = glm::dmat4(glm::make_mat4(values.data() + 16 * j));
        }
        skins.push_back(std::move(skin));
    }
    return skins;
}

std::vector<ViewAnimation> viewAnimations(const tinygltf::Model& model, const std::string& source,
                                          std::vector<std::string>& warnings) {
    std::vector<ViewAnimation> animations;
    for (std::size_t a = 0; a < model.animations.size(); ++a) {
        const tinygltf::Animation& file = model.animations[a];
        const std::string path = source + ": " + at("animations", a);
        ViewAnimation animation{.name = file.name.empty() ? "animation " + std::to_string(a) : file.name};
        std::vector<bool> samplerUsed(file.samplers.size(), false);
        for (std::size_t s = 0; s < file.samplers.size(); ++s) {
            const tinygltf::AnimationSampler& sampler = file.samplers[s];
            const std::string samplerPath = path + "." + at("samplers", s);
            AnimationSampler read;
            if (sampler.interpolation.empty() || sampler.interpolation == "LINEAR")
                read.interpolation = Interpolation::Linear;
            else if (sampler.interpolation == "STEP")
                read.interpolation = Interpolation::Step;
            else if (sampler.interpolation == "CUBICSPLINE")
                read.interpolation = Interpolation::CubicSpline;
            else
                throw Error(samplerPath + ".interpolation: \"" + sampler.interpolation +
                            "\" is not LINEAR, STEP or CUBICSPLINE");
            read.times = readFloats(model, sampler.input, AccessorUse::KeyTimes, 1, samplerPath + ".input");
            if (read.times.empty()) throw Error(samplerPath + ".input: an animation sampler needs a key");
            for (std::size_t k = 1; k < read.times.size(); ++k)
                if (read.times[k] < read.times[k - 1])
                    throw Error(samplerPath + ".input: key times must increase (element " +
                                std::to_string(k) + ": " + std::to_string(read.times[k]) + " after " +
                                std::to_string(read.times[k - 1]) + ")");
            animation.samplers.push_back(std::move(read));
        }
        for (std::size_t c = 0; c < file.channels.size(); ++c) {
            const tinygltf::AnimationChannel& channel = file.channels[c];
            const std::string channelPath = path + "." + at("channels", c);
            if (channel.target_node < 0) continue; // no target node: the specification says to ignore it
            if (channel.target_node >= static_cast<int>(model.nodes.size()))
                throw Error(channelPath + ".target.node: node " + std::to_string(channel.target_node) +
                            " does not exist");
            if (channel.sampler < 0 || channel.sampler >= static_cast<int>(file.samplers.size()))
                throw Error(channelPath + ".sampler: sampler " + std::to_string(channel.sampler) +
                            " does not exist");
            AnimationChannel read{.sampler = channel.sampler, .node = channel.target_node};
            int width = 0;
            if (channel.target_path == "translation") {
                read.path = AnimationPath::Translation, width = 3;
            } else if (channel.target_path == "rotation") {
                read.path = AnimationPath::Rotation, width = 4;
            } else if (channel.target_path == "scale") {
                read.path = AnimationPath::Scale, width = 3;
            } else if (channel.target_path == "weights") {
                read.path = AnimationPath::Weights, width = targetCount(model, channel.target_node);
                if (width == 0)
                    throw Error(channelPath + ".target: animates the weights of node " +
                                std::to_string(channel.target_node) + ", whose mesh has no morph targets");
            } else {
                warnings.push_back(channelPath + ".target.path: \"" + channel.target_path +
                                   "\" is not animated by texgraph-view");
                continue;
            }
            if (model.nodes[static_cast<std::size_t>(channel.target_node)].matrix.size() == 16 &&
                read.path != AnimationPath::Weights)
                throw Error(channelPath + ".target: node " + std::to_string(channel.target_node) +
                            " has a matrix, which glTF forbids animating");
            AnimationSampler& sampler = animation.samplers[static_cast<std::size_t>(channel.sampler)];
            const auto& fileSampler = file.samplers[static_cast<std::size_t>(channel.sampler)];
            const std::string outputPath =
                path + "." + at("samplers", static_cast<std::size_t>(channel.sampler)) + ".output";
            if (!samplerUsed[static_cast<std::size_t>(channel.sampler)]) {
                const AccessorUse use =
                    read.path == AnimationPath::Translation || read.path == AnimationPath::Scale
                        ? AccessorUse::KeyValues
                        : AccessorUse::KeyNormalized;
                sampler.values = readFloats(model, fileSampler.output, use,
                                            read.path == AnimationPath::Weights ? 1 : width, outputPath);
                sampler.width = width;
                samplerUsed[static_cast<std::size_t>(channel.sampler)] = true;
            } else if (sampler.width != width) {
                throw Error(channelPath + ": sampler " + std::to_string(channel.sampler) +
                            " is used for values of another size");
            }
            const std::size_t perKey = sampler.interpolation == Interpolation::CubicSpline ? 3 : 1;
            const std::size_t expected = sampler.times.size() * perKey * static_cast<std::size_t>(width);
            if (sampler.values.size() != expected)
                throw Error(outputPath + ": " + std::to_string(sampler.values.size()) + " values, but " +
                            std::to_string(sampler.times.size()) + " keys of " + std::to_string(width) +
                            (perKey == 3 ? " (cubic spline: in-tangent, value, out-tangent)" : "") +
                            " need " + std::to_string(expected));
            animation.channels.push_back(read);
        }
        animation.start = std::numeric_limits<float>::max();
        animation.end = 0.0f;
        for (const auto& sampler : animation.samplers) {
            animation.start = std::min(animation.start, sampler.times.front());
            animation.end = std::max(animation.end, sampler.times.back());
        }
        if (animation.samplers.empty()) animation.start = 0.0f;
        animations.push_back(std::move(animation));
    }
    return animations;
}

} // namespace texgraph
