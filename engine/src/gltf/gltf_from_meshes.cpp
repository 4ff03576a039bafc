// A glTF document for meshes defined in code (the built-in scenes), so that they are written the same way
// as a loaded model.
#include "gltf/gltf_buffer_writer.hpp"
#include "gltf/gltf_document.hpp"

namespace texgraph {

GltfDocument GltfDocument::fromMeshes(std::span<const lightmap::SceneMesh> meshes, const std::string& name) {
    auto impl = std::make_unique<Impl>();
    impl->name = name;
    tinygltf::Model& model = impl->model;
    model.asset.version = "2.0";
    model.asset.generator = "texgraph";
    model.buffers.emplace_back();
    GltfBufferWriter writer(model, model.buffers[0].data, 0);
    tinygltf::Scene scene;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const MeshData& geometry = meshes[m].geometry;
        std::vector<float> positions, normals, uv0;
        for (const Vertex& vertex : geometry.vertices) {
            positions.insert(positions.end(), {vertex.position.x, vertex.position.y, vertex.position.z});
            normals.insert(normals.end(), {vertex.normal.x, vertex.normal.y, vertex.normal.z});
            uv0.insert(uv0.end(), {vertex.uv0.x, vertex.uv0.y});
        }
        const std::size_t count = geometry.vertices.size();
        auto bytes = [](const auto& values) { return reinterpret_cast<const unsigned char*>(values.data()); };
        tinygltf::Primitive primitive;
        primitive.mode = TINYGLTF_MODE_TRIANGLES;
        primitive.attributes["POSITION"] =
            writer.add(bytes(positions), count, 12, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, false,
                       TINYGLTF_TARGET_ARRAY_BUFFER, true);
        primitive.attributes["NORMAL"] =
            writer.add(bytes(normals), count, 12, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, false,
                       TINYGLTF_TARGET_ARRAY_BUFFER, false);
        primitive.attributes["TEXCOORD_0"] =
            writer.add(bytes(uv0), count, 8, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, false,
                       TINYGLTF_TARGET_ARRAY_BUFFER, false);
        primitive.indices = writer.add(bytes(geometry.indices), geometry.indices.size(), 4,
                                       TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, false,
                                       TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false);
        tinygltf::Mesh mesh;
        mesh.name = meshes[m].name;
        mesh.primitives.push_back(primitive);
        model.meshes.push_back(mesh);
        tinygltf::Node node;
        node.name = meshes[m].name;
        node.mesh = static_cast<int>(m);
        model.nodes.push_back(node);
        scene.nodes.push_back(static_cast<int>(m));
        impl->instances.push_back({.node = static_cast<int>(m), .mesh = static_cast<int>(m), .primitive = 0});
    }
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    return GltfDocument(std::move(impl));
}

} // namespace texgraph
