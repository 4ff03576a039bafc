// What GltfDocument holds behind its public face: the TinyGLTF model, the encoded bytes of its images (so
// that they are written back unchanged) and the scene's primitive instances.
#pragma once

#include "texgraph/gltf_mesh_io.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <glm/glm.hpp>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace texgraph {

// One drawn primitive: the node that draws it and its world matrix.
struct GltfInstance {
    int node = -1; // -1: a document without nodes
    int mesh = -1;
    int primitive = -1;
    glm::dmat4 world{1.0};
    bool mirrored = false; // det(world) < 0: glTF then treats clockwise triangles as front faces
};

struct GltfDocument::Impl {
    std::filesystem::path path;
    std::string name; // for messages: the file, or the built-in scene's name
    tinygltf::Model model;
    std::vector<std::vector<unsigned char>> encodedImages; // per image, as read (empty when not read)
    std::vector<GltfInstance> instances;
    std::vector<std::filesystem::path> inputFiles;

    std::string primitiveName(const GltfInstance& instance) const;
};

// Reads a .gltf or .glb with TinyGLTF after checking its external URIs (gltf_uris.hpp): the model, the
// encoded images (decoded through OpenImageIO too when `decodeImages`, so that a broken one is an error
// now), the files it was read from and the scene's primitive instances. TinyGLTF's warnings are appended to
// `warnings`, each naming the file.
std::unique_ptr<GltfDocument::Impl> readGltfFile(const std::filesystem::path& path,
                                                 std::vector<std::string>* warnings, bool decodeImages);

// Visits every node of the scene (the default scene, else the first, else all root nodes) once, parents
// first, with its world matrix. Throws for a node reached twice (a cycle, or two parents) or an index out
// of range.
void visitSceneNodes(const tinygltf::Model& model, const std::string& source,
                     const std::function<void(int node, const glm::dmat4& world)>& visit);

// The scene's primitives, one per drawing node; in a document without nodes, every mesh's primitives once
// (node -1, identity matrix).
std::vector<GltfInstance> sceneInstances(const tinygltf::Model& model, const std::string& source);

// A URI's percent-escapes decoded ("my%20file.png" is "my file.png" on disk).
std::string percentDecoded(const std::string& uri);

// A node's local matrix from `matrix` or its translation, rotation and scale.
glm::dmat4 localMatrix(const tinygltf::Node& node);

} // namespace texgraph
