// The node hierarchy of a glTF scene: world matrices, and which primitives are drawn where.
#include "gltf/gltf_document.hpp"
#include "texgraph/error.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace texgraph {

glm::dmat4 localMatrix(const tinygltf::Node& node) {
    if (node.matrix.size() == 16)
        return glm::make_mat4(node.matrix.data()); // column-major, as glTF stores it
    glm::dmat4 matrix(1.0);
    if (node.translation.size() == 3)
        matrix =
            glm::translate(matrix, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4) // glTF quaternions are (x, y, z, w); glm's constructor takes w first
        matrix *= glm::mat4_cast(
            glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
    if (node.scale.size() == 3)
        matrix = glm::scale(matrix, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    return matrix;
}

namespace {

// The nodes must form a forest: every child index exists, no node has two parents, and following parents
// never comes back to where it started. Checked for all nodes, also those no scene reaches.
void checkHierarchy(const tinygltf::Model& model, const std::string& source) {
    const int nodeCount = static_cast<int>(model.nodes.size());
    std::vector<int> parent(model.nodes.size(), -1);
    for (int n = 0; n < nodeCount; ++n)
        for (int child : model.nodes[static_cast<std::size_t>(n)].children) {
            if (child < 0 || child >= nodeCount)
                throw Error(source + ": node " + std::to_string(n) + ": child node " + std::to_string(child) +
                            " does not exist");
            int& childParent = parent[static_cast<std::size_t>(child)];
            if (childParent >= 0)
                throw Error(source + ": node " + std::to_string(child) + " has two parents (nodes " +
                            std::to_string(childParent) + " and " + std::to_string(n) + ")");
            childParent = n;
        }
    for (int n = 0; n < nodeCount; ++n) {
        int steps = 0;
        for (int at = parent[static_cast<std::size_t>(n)]; at >= 0; at = parent[static_cast<std::size_t>(at)])
            if (at == n || ++steps > nodeCount)
                throw Error(source + ": node " + std::to_string(n) +
                            " is its own ancestor (a cycle in the node hierarchy)");
    }
}

} // namespace

void visitSceneNodes(const tinygltf::Model& model, const std::string& source,
                     const std::function<void(int node, const glm::dmat4& world)>& visit) {
    checkHierarchy(model, source);
    const int nodeCount = static_cast<int>(model.nodes.size());
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        const int scene =
            model.defaultScene >= 0 && model.defaultScene < static_cast<int>(model.scenes.size())
                ? model.defaultScene
                : 0;
        roots = model.scenes[static_cast<std::size_t>(scene)].nodes;
    } else { // no scene: every node that is nobody's child
        std::vector<bool> isChild(model.nodes.size(), false);
        for (const auto& node : model.nodes)
            for (int child : node.children)
                if (child >= 0 && child < nodeCount) isChild[static_cast<std::size_t>(child)] = true;
        for (int n = 0; n < nodeCount; ++n)
            if (!isChild[static_cast<std::size_t>(n)]) roots.push_back(n);
    }
    std::vector<bool> visited(model.nodes.size(), false);
    std::vector<std::pair<int, glm::dmat4>> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it)
        stack.emplace_back(*it, glm::dmat4(1.0));
    while (!stack.empty()) {
        const auto [index, parent] = stack.back();
        stack.pop_back();
        if (index < 0 || index >= nodeCount)
            throw Error(source + ": node " + std::to_string(index) + " does not exist");
        if (visited[static_cast<std::size_t>(index)])
            throw Error(source + ": node " + std::to_string(index) +
                        " is reached twice (a cycle in the node hierarchy, or a node with two parents)");
        visited[static_cast<std::size_t>(index)] = true;
        const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(index)];
        const glm::dmat4 world = parent * localMatrix(node);
        visit(index, world);
        for (auto child = node.children.rbegin(); child != node.children.rend(); ++child)
            stack.emplace_back(*child, world);
    }
}

std::vector<GltfInstance> sceneInstances(const tinygltf::Model& model, const std::string& source) {
    std::vector<GltfInstance> instances;
    if (model.nodes.empty()) { // a document of bare meshes: each is baked once, where it stands
        for (int m = 0; m < static_cast<int>(model.meshes.size()); ++m)
            for (int p = 0; p < static_cast<int>(model.meshes[static_cast<std::size_t>(m)].primitives.size());
                 ++p)
                instances.push_back({.node = -1, .mesh = m, .primitive = p});
        return instances;
    }
    visitSceneNodes(model, source, [&](int index, const glm::dmat4& world) {
        const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(index)];
        if (node.mesh < 0) return;
        if (node.mesh >= static_cast<int>(model.meshes.size()))
            throw Error(source + ": node " + std::to_string(index) + ": mesh " + std::to_string(node.mesh) +
                        " does not exist");
        const auto& primitives = model.meshes[static_cast<std::size_t>(node.mesh)].primitives;
        for (int p = 0; p < static_cast<int>(primitives.size()); ++p)
            instances.push_back({.node = index,
                                 .mesh = node.mesh,
                                 .primitive = p,
                                 .world = world,
                                 .mirrored = glm::determinant(glm::dmat3(world)) < 0.0});
    });
    return instances;
}

std::string GltfDocument::Impl::primitiveName(const GltfInstance& instance) const {
    const std::string& meshName = model.meshes[static_cast<std::size_t>(instance.mesh)].name;
    return name + ": mesh " + std::to_string(instance.mesh) +
           (meshName.empty() ? "" : " \"" + meshName + "\"") + " primitive " +
           std::to_string(instance.primitive) +
           (instance.node >= 0 ? " (node " + std::to_string(instance.node) + ")" : "");
}

} // namespace texgraph
