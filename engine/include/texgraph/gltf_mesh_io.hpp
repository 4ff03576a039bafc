// glTF 2.0 in and out (through TinyGLTF, with images decoded by OpenImageIO): the triangle primitives of a
// document's scene in world space, its KHR_lights_punctual lights, and the same document written back with
// a light-map UV set (TEXCOORD_1) on every baked primitive. Errors name the file and what is wrong.
#pragma once

#include "texgraph/lightmap_bake.hpp"
#include "texgraph/lightmap_lights.hpp"
#include "texgraph/lightmap_scene.hpp"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace texgraph {

// The files a document is written as, all in memory until they are written together.
struct GltfFiles {
    std::string gltfName; // "<stem>.gltf"
    std::string gltfText;
    std::string binName; // "<stem>.bin", the one buffer every buffer of the source was merged into
    std::vector<std::byte> bin;
    // Image files the document references by relative URI, copied unchanged: path relative to the output
    // folder, and the source file.
    std::vector<std::pair<std::filesystem::path, std::filesystem::path>> copies;
};

// One atlas's light map as a baked document references it: the EXR (extras.lightmap), and the PNG that
// MOZ_lightmap names with its intensity (the PNG's texel times it is the irradiance).
struct LightmapFiles {
    std::string exr;
    std::string png;
    float intensity = 1.0f;
};

class GltfDocument {
public:
    // Reads a .gltf (with its external buffers and images) or a .glb. Every image is decoded (OpenImageIO),
    // so a broken one is an error. Only triangle primitives are accepted; the scene is the document's
    // default scene, else its first, else every root node (and in a document without nodes, every mesh
    // once, untransformed). Every accessor a scene primitive uses is range-checked here, so that errors
    // come before any baking. TinyGLTF's warnings are appended to `warnings`.
    static GltfDocument load(const std::filesystem::path& path, std::vector<std::string>* warnings = nullptr);
    // A document made from meshes (the built-in scenes): one node and one primitive per mesh, no
    // materials, positions, normals, TEXCOORD_0 and indices.
    static GltfDocument fromMeshes(std::span<const lightmap::SceneMesh> meshes, const std::string& name);

    GltfDocument(GltfDocument&&) noexcept;
    GltfDocument& operator=(GltfDocument&&) noexcept;
    ~GltfDocument();

    const std::filesystem::path& path() const; // empty for fromMeshes
    // Every triangle primitive of the scene once per node that draws it, in world space: positions by the
    // node's world matrix, normals by its inverse transpose, triangles reordered where the matrix mirrors so
    // that they stay counter-clockwise. TEXCOORD_0 goes to uv0, TEXCOORD_1 .. TEXCOORD_3 (when present) to
    // uv1 .. uv3. The material gives the albedo (baseColorFactor × (1 − metallicFactor)) and the emission
    // (emissiveFactor × KHR_materials_emissive_strength) without their textures, whose files are named for
    // applyTextureMeans.
    std::vector<lightmap::SceneMesh> sceneMeshes() const;
    // The KHR_lights_punctual lights of the scene's nodes, in world space (glTF's candela and lux read as
    // intensity and irradiance; `range` is ignored).
    lightmap::LightSet lights() const;
    // The files this document was read from (the document, external buffers and images).
    std::vector<std::filesystem::path> inputFiles() const;

    // The document with each scene primitive replaced by `baked[i]` (same order as sceneMeshes()): every
    // attribute, morph target and the indices gathered through BakedMesh::sourceVertex, plus TEXCOORD_1, and
    // the primitive's extras.lightmap = {"image": lightmaps[atlas].exr, "texCoord": 1}. Each primitive's
    // material becomes, per atlas, a copy with Mozilla's MOZ_lightmap extension ({"index": a texture of
    // lightmaps[atlas].png, "texCoord": 1, "intensity"}), which other viewers read too. A mesh drawn by
    // several nodes is copied for every node after the first, since each instance has its own light map
    // coordinates. Everything else is kept; buffers are merged into one .bin.
    GltfFiles withLightmapUvs(std::span<const lightmap::BakedMesh> baked,
                              std::span<const LightmapFiles> lightmaps, const std::string& stem) const;

    struct Impl; // TinyGLTF's model and what was read with it; defined in the engine's sources only

private:
    explicit GltfDocument(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

// Multiplies each mesh's albedo and emission by the mean linear colour of its base colour and emissive
// texture files (each file read once): the constant per mesh that the bake's bounces and area lights use.
// A file that cannot be read leaves its factor as it is and is named in `warnings`.
void applyTextureMeans(std::vector<lightmap::SceneMesh>& meshes, std::vector<std::string>& warnings);

} // namespace texgraph
