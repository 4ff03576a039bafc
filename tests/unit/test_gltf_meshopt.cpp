// EXT_meshopt_compression on files the test writes with meshoptimizer's own encoders, as gltfpack lays them
// out: compressed views in one buffer, their decoded places in a fallback buffer that has no data. Positions
// (ATTRIBUTES) come back bit for bit, octahedral normals (with KHR_mesh_quantization's normalized bytes)
// within their 8-bit steps, triangle indices exactly; a garbled stream or an unknown mode is an error that
// names the view's JSON path.
#include "gltf_builder.hpp"
#include "texgraph/error.hpp"
#include "texgraph/view_scene.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <meshoptimizer.h>

namespace texgraph {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::loadViewSceneError;

const std::vector<float> kPositions = {-1, -1, 0, 1, -1, 0.25f, 1, 1, 0.5f, -1, 1, 0.75f};
const std::vector<float> kNormals = {0, 0, 1, 0.6f, 0, 0.8f, 0, -0.6f, 0.8f, 0.48f, 0.6f, 0.64f};
const std::vector<unsigned int> kIndices = {0, 1, 2, 0, 2, 3};

struct Compressed {
    std::string bytes;
    std::size_t stride, count;
};

fs::path writeMeshoptQuad(const fs::path& dir, bool garble, const std::string& mode = "ATTRIBUTES") {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string bin; // buffer 0: the compressed streams
    const auto add = [&](const std::vector<unsigned char>& data) {
        while (bin.size() % 4 != 0)
            bin.push_back('\0');
        const std::size_t offset = bin.size();
        bin.append(data.begin(), data.end());
        return std::pair<std::size_t, std::size_t>(offset, data.size());
    };
    std::vector<unsigned char> positions(meshopt_encodeVertexBufferBound(4, 12));
    positions.resize(
        meshopt_encodeVertexBuffer(positions.data(), positions.size(), kPositions.data(), 4, 12));
    std::vector<std::int8_t> octahedral(16);
    meshopt_encodeFilterOct(
        octahedral.data(), 4, 4, 8,
        [] {
            std::vector<float> withW;
            for (std::size_t v = 0; v < 4; ++v)
                withW.insert(withW.end(), {kNormals[3 * v], kNormals[3 * v + 1], kNormals[3 * v + 2], 1.0f});
            return withW;
        }()
            .data());
    std::vector<unsigned char> normals(meshopt_encodeVertexBufferBound(4, 4));
    normals.resize(meshopt_encodeVertexBuffer(normals.data(), normals.size(), octahedral.data(), 4, 4));
    std::vector<unsigned char> indices(meshopt_encodeIndexBufferBound(6, 4));
    indices.resize(meshopt_encodeIndexBuffer(indices.data(), indices.size(), kIndices.data(), 6));
    if (garble)
        for (std::size_t i = 1; i < positions.size(); ++i)
            positions[i] ^= 0xa5;
    const auto [pOffset, pLength] = add(positions);
    const auto [nOffset, nLength] = add(normals);
    const auto [iOffset, iLength] = add(indices);
    std::ofstream(dir / "compressed.bin", std::ios::binary) << bin;

    const auto compressedView = [](std::size_t fallbackOffset, std::size_t fallbackLength, std::size_t offset,
                                   std::size_t length, std::size_t stride, std::size_t count,
                                   const std::string& m, const char* filter) {
        return json{{"buffer", 1},
                    {"byteOffset", fallbackOffset},
                    {"byteLength", fallbackLength},
                    {"extensions",
                     {{"EXT_meshopt_compression",
                       {{"buffer", 0},
                        {"byteOffset", offset},
                        {"byteLength", length},
                        {"byteStride", stride},
                        {"count", count},
                        {"mode", m},
                        {"filter", filter}}}}}};
    };
    json views = json::array({compressedView(0, 48, pOffset, pLength, 12, 4, mode, "NONE"),
                              compressedView(48, 16, nOffset, nLength, 4, 4, "ATTRIBUTES", "OCTAHEDRAL"),
                              compressedView(64, 12, iOffset, iLength, 2, 6, "TRIANGLES", "NONE")});
    views[0]["byteStride"] = 12;
    views[1]["byteStride"] = 4;
    json document = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", {"EXT_meshopt_compression", "KHR_mesh_quantization"}},
        {"extensionsRequired", {"EXT_meshopt_compression", "KHR_mesh_quantization"}},
        {"buffers", json::array({{{"uri", "compressed.bin"}, {"byteLength", bin.size()}},
                                 {{"byteLength", 76},
                                  {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}})},
        {"bufferViews", views},
        {"accessors",
         json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
                      {{"bufferView", 1},
                       {"componentType", 5120},
                       {"normalized", true},
                       {"count", 4},
                       {"type", "VEC3"}},
                      {{"bufferView", 2}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}})},
        {"meshes",
         json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}},
                                                    {"indices", 2}}})}}})},
        {"nodes", json::array({{{"mesh", 0}}})},
        {"scenes", json::array({{{"nodes", {0}}}})}};
    std::ofstream(dir / "scene.gltf") << document.dump(1);
    return dir / "scene.gltf";
}

const fs::path kOutput = fs::path(TEXGRAPH_TEST_OUTPUT_DIR) / "meshopt";

TEST(MeshoptCompression, ViewsDecodeToWhatWasEncoded) {
    const ViewScene scene = loadViewScene(writeMeshoptQuad(kOutput / "plain", false));
    ASSERT_EQ(scene.primitives.size(), 1u);
    const MeshData& mesh = scene.primitives[0].mesh;
    ASSERT_EQ(mesh.vertices.size(), 4u);
    for (std::size_t v = 0; v < 4; ++v) {
        EXPECT_EQ(mesh.vertices[v].position,
                  glm::vec3(kPositions[3 * v], kPositions[3 * v + 1], kPositions[3 * v + 2]))
            << "vertex " << v << ": ATTRIBUTES are lossless";
        const glm::vec3 normal(kNormals[3 * v], kNormals[3 * v + 1], kNormals[3 * v + 2]);
        // 8-bit octahedral: about 1/127 per component, renormalized on reading.
        EXPECT_GT(glm::dot(mesh.vertices[v].normal, normal), 0.9995f) << "vertex " << v;
    }
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>(kIndices.begin(), kIndices.end())));
}

TEST(MeshoptCompression, BadStreamsAreErrorsNamingTheView) {
    const std::string garbled = loadViewSceneError(writeMeshoptQuad(kOutput / "garbled", true));
    EXPECT_NE(
        garbled.find("bufferViews[0].extensions.EXT_meshopt_compression: meshoptimizer cannot decode it"),
        std::string::npos)
        << garbled;
    const std::string mode = loadViewSceneError(writeMeshoptQuad(kOutput / "mode", false, "SPLINES"));
    EXPECT_NE(
        mode.find("bufferViews[0].extensions.EXT_meshopt_compression.mode: \"SPLINES\" is not ATTRIBUTES"),
        std::string::npos)
        << mode;
}

} // namespace
} // namespace texgraph
