// KHR_draco_mesh_compression on the shared Box (glTF-Draco): decoded, it is the unit cube its accessors'
// bounds declare, twelve triangles whose vertex normals agree with their faces; a damaged compressed buffer
// is an error naming the primitive's JSON path, never a crash.
#include "texgraph/error.hpp"
#include "texgraph/view_scene.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace texgraph {
namespace {

namespace fs = std::filesystem;

const fs::path kBox = fs::path(TEXGRAPH_SHARED_DIR) / "assets" / "models" / "Box" / "glTF-Draco";

TEST(DracoMeshCompression, TheSharedBoxDecodesToTheUnitCube) {
    if (!fs::exists(kBox)) GTEST_SKIP() << kBox.string() << ": ../shared is absent";
    const ViewScene scene = loadViewScene(kBox / "Box.gltf");
    ASSERT_EQ(scene.primitives.size(), 1u);
    const ViewPrimitive& box = scene.primitives[0];
    EXPECT_EQ(box.mesh.vertices.size(), 24u);
    ASSERT_EQ(box.mesh.indices.size(), 36u);
    // Positions are stored in Draco's quantized steps: the accessor's max is 0.50049.
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(scene.boundsMin[axis], -0.5f, 1e-3f) << axis;
        EXPECT_NEAR(scene.boundsMax[axis], 0.5f, 1e-3f) << axis;
    }
    for (std::size_t t = 0; t < 36; t += 3) {
        const glm::vec3 a = box.mesh.vertices[box.mesh.indices[t]].position;
        const glm::vec3 b = box.mesh.vertices[box.mesh.indices[t + 1]].position;
        const glm::vec3 c = box.mesh.vertices[box.mesh.indices[t + 2]].position;
        const glm::vec3 face = glm::normalize(glm::cross(b - a, c - a));
        for (int corner = 0; corner < 3; ++corner) {
            const glm::vec3 n = glm::normalize(box.mesh.vertices[box.mesh.indices[t + corner]].normal);
            EXPECT_GT(glm::dot(face, n), 0.999f) << "triangle " << t / 3 << " corner " << corner;
        }
    }
}

TEST(DracoMeshCompression, ADamagedCompressedBufferIsAnError) {
    if (!fs::exists(kBox)) GTEST_SKIP() << kBox.string() << ": ../shared is absent";
    const fs::path dir = fs::path(TEXGRAPH_TEST_OUTPUT_DIR) / "draco-damaged";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ifstream in(kBox / "Box.bin", std::ios::binary);
    std::string bin((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::size_t i = 8; i < bin.size(); ++i)
        bin[i] = static_cast<char>(0x5a ^ bin[i]); // the header kept, the entropy-coded body garbled
    std::ofstream(dir / "Box.bin", std::ios::binary) << bin;
    fs::copy_file(kBox / "Box.gltf", dir / "Box.gltf");
    try {
        loadViewScene(dir / "Box.gltf");
        FAIL() << "a garbled Draco buffer was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("meshes[0].primitives[0].extensions.KHR_draco_mesh_compression"),
                  std::string::npos)
            << e.what();
    }
    // A buffer view past its buffer.
    std::ifstream gltfIn(kBox / "Box.gltf");
    nlohmann::json document = nlohmann::json::parse(gltfIn);
    document["bufferViews"][0]["byteLength"] = 4000;
    std::ofstream(dir / "Box.gltf") << document.dump();
    std::ofstream(dir / "Box.bin", std::ios::binary) << std::string(120, '\0');
    try {
        loadViewScene(dir / "Box.gltf");
        FAIL() << "a buffer view past its buffer was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("Box.gltf"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace texgraph
