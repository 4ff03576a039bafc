// glTF in and out: BoxTextured (as .gltf, .glb and embedded) bakes into the three outputs, and the written
// document reloads with a TEXCOORD_1 in [0, 1] on every vertex of every primitive; a hand-made document
// shows node transforms, mirroring, a mesh drawn twice and KHR_lights_punctual.
#include "lightmap_test_support.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gltf_mesh_io.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/lightmap_outputs.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

namespace texgraph::lightmap {
namespace {

using namespace testing;
namespace fs = std::filesystem;

fs::path outputFolder(const std::string& name) {
    const fs::path folder = fs::path(TEXGRAPH_TEST_OUTPUT_DIR) / ("lightmap-" + name);
    fs::remove_all(folder);
    return folder;
}

// TinyGLTF on its own, as any other reader would load the output; images are not decoded.
tinygltf::Model loadWithTinyGltf(const fs::path& path) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader([](tinygltf::Image*, int, std::string*, std::string*, int, int,
                             const unsigned char*, int, void*) { return true; },
                          nullptr);
    tinygltf::Model model;
    std::string error, warning;
    EXPECT_TRUE(loader.LoadASCIIFromFile(&model, &error, &warning, path.string())) << error;
    return model;
}

std::vector<glm::vec2> floatVec2(const tinygltf::Model& model, int index) {
    const auto& accessor = model.accessors[static_cast<std::size_t>(index)];
    EXPECT_EQ(accessor.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
    EXPECT_EQ(accessor.type, TINYGLTF_TYPE_VEC2);
    const auto& view = model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
    const auto& buffer = model.buffers[static_cast<std::size_t>(view.buffer)];
    const std::size_t stride = view.byteStride ? view.byteStride : 8;
    std::vector<glm::vec2> values(accessor.count);
    for (std::size_t i = 0; i < accessor.count; ++i)
        std::memcpy(&values[i], buffer.data.data() + view.byteOffset + accessor.byteOffset + i * stride, 8);
    return values;
}

void expectUv1OnEveryVertex(const fs::path& gltf, const std::string& lightmapName) {
    const tinygltf::Model model = loadWithTinyGltf(gltf);
    std::size_t primitives = 0;
    for (const auto& mesh : model.meshes)
        for (const auto& primitive : mesh.primitives) {
            ++primitives;
            ASSERT_TRUE(primitive.attributes.count("TEXCOORD_1"));
            const auto uv1 = floatVec2(model, primitive.attributes.at("TEXCOORD_1"));
            EXPECT_EQ(uv1.size(),
                      model.accessors[static_cast<std::size_t>(primitive.attributes.at("POSITION"))].count);
            for (const glm::vec2& uv : uv1) {
                EXPECT_GE(uv.x, 0.0f);
                EXPECT_LE(uv.x, 1.0f);
                EXPECT_GE(uv.y, 0.0f);
                EXPECT_LE(uv.y, 1.0f);
            }
            EXPECT_EQ(primitive.extras.Get("lightmap").Get("image").Get<std::string>(), lightmapName);
        }
    EXPECT_GT(primitives, 0u);
}

TEST(LightmapGltf, BoxTexturedBakesIntoTheThreeOutputsAndReloadsWithUv1) {
    const fs::path models = fs::path(TEXGRAPH_SHARED_DIR) / "assets" / "models" / "BoxTextured";
    if (!fs::exists(models)) GTEST_SKIP() << models.string() << ": ../shared is absent";
    const LightSet lights =
        readLightsFile(fs::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR) / ".." / "bake" / "box_lights.json");
    for (const char* variant :
         {"glTF/BoxTextured.gltf", "glTF-Binary/BoxTextured.glb", "glTF-Embedded/BoxTextured.gltf"}) {
        SCOPED_TRACE(variant);
        const GltfDocument document = GltfDocument::load(models / variant);
        Scene scene{.meshes = document.sceneMeshes(), .lights = lights};
        ASSERT_EQ(scene.meshes.size(), 1u);
        for (const Vertex& v :
             scene.meshes[0].geometry.vertices) // the node's matrix is applied: still a unit cube
            EXPECT_LE(std::max({std::abs(v.position.x), std::abs(v.position.y), std::abs(v.position.z)}),
                      0.5f + 1e-6f);
        const BakeResult result = bake(scene, smallBake(16, 64));
        EXPECT_EQ(result.packed.charts.size(), 6u);
        EXPECT_TRUE(allFinite(result));
        const fs::path out = outputFolder(fs::path(variant).parent_path().string());
        const auto written = writeBakeOutputs(out, "BoxTextured", result, document);
        for (const char* file :
             {"BoxTextured_lightmap.exr", "BoxTextured_lightmap.png", "BoxTextured.gltf", "BoxTextured.bin"})
            EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
        EXPECT_EQ(fs::exists(out / "CesiumLogoFlat.png"), std::string(variant).starts_with("glTF/"))
            << "an external image is copied beside the output; embedded ones stay embedded";
        expectUv1OnEveryVertex(out / "BoxTextured.gltf", "BoxTextured_lightmap.exr");

        // The engine's own reader sees the same vertices with the light-map coordinates.
        const auto reloaded = GltfDocument::load(out / "BoxTextured.gltf").sceneMeshes();
        ASSERT_EQ(reloaded.size(), 1u);
        const MeshData& baked = result.meshes[0].geometry;
        ASSERT_EQ(reloaded[0].geometry.vertices.size(), baked.vertices.size());
        EXPECT_EQ(reloaded[0].geometry.indices, baked.indices);
        for (std::size_t i = 0; i < baked.vertices.size(); ++i) {
            EXPECT_EQ(reloaded[0].geometry.vertices[i].uv1, baked.vertices[i].uv1);
            EXPECT_NEAR(glm::length(reloaded[0].geometry.vertices[i].position - baked.vertices[i].position),
                        0.0f, 1e-6f);
            EXPECT_EQ(reloaded[0].geometry.vertices[i].uv0, baked.vertices[i].uv0);
        }
        // The EXR holds the baked floats exactly.
        const Image exr = readImage(out / "BoxTextured_lightmap.exr", ColorSpace::Linear);
        EXPECT_EQ(exr.pixels, result.atlases[0].irradiance.pixels);
        double brightest = 0.0;
        for (float value : exr.pixels)
            brightest = std::max(brightest, static_cast<double>(value));
        EXPECT_GT(brightest, 0.1) << "the box is lit";
    }
}

// A document written here: one triangle mesh drawn by two nodes (the second mirrored in x) and a point
// light on a third node, in a .gltf with an external .bin.
fs::path writeTwoInstanceDocument(const fs::path& folder) {
    fs::create_directories(folder);
    const float positions[] = {0, 0, 0, 1, 0, 0, 0, 0, -1};
    const std::uint16_t indices[] = {0, 1, 2, 0};
    std::ofstream(folder / "two.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(positions), sizeof positions)
        .write(reinterpret_cast<const char*>(indices), sizeof indices);
    std::ofstream(folder / "two.gltf") << R"({
  "asset": {"version": "2.0"},
  "extensionsUsed": ["KHR_lights_punctual"],
  "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": 8.0}]}},
  "scene": 0,
  "scenes": [{"nodes": [0, 1, 2]}],
  "nodes": [
    {"mesh": 0, "translation": [0, 0, 0], "name": "first"},
    {"mesh": 0, "translation": [5, 0, 0], "scale": [-1, 1, 1], "name": "mirrored"},
    {"translation": [2, 3, -0.5], "extensions": {"KHR_lights_punctual": {"light": 0}}}
  ],
  "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, -1], "max": [1, 0, 0]},
    {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}
  ],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
  "buffers": [{"byteLength": 44, "uri": "two.bin"}]
})";
    return folder / "two.gltf";
}

TEST(LightmapGltf, NodesMirroringInstancesAndPunctualLights) {
    const fs::path input = writeTwoInstanceDocument(outputFolder("two-input"));
    const GltfDocument document = GltfDocument::load(input);
    const auto meshes = document.sceneMeshes();
    ASSERT_EQ(meshes.size(), 2u);
    EXPECT_EQ(meshes[1].geometry.vertices[1].position, glm::vec3(4, 0, 0)) << "translated and mirrored";
    // Both instances face +y in world space: the mirrored one had its winding turned around.
    for (const auto& mesh : meshes) {
        const auto& v = mesh.geometry.vertices;
        const auto& i = mesh.geometry.indices;
        EXPECT_GT(glm::cross(v[i[1]].position - v[i[0]].position, v[i[2]].position - v[i[0]].position).y,
                  0.0f)
            << mesh.name;
    }
    const LightSet lights = document.lights();
    ASSERT_EQ(lights.lights.size(), 1u);
    EXPECT_EQ(std::get<PointLight>(lights.lights[0]).position, glm::dvec3(2, 3, -0.5));
    EXPECT_EQ(std::get<PointLight>(lights.lights[0]).intensity, 8.0);

    const BakeResult result = bake(Scene{.meshes = meshes, .lights = lights}, smallBake(16, 64));
    const fs::path out = outputFolder("two-output");
    writeBakeOutputs(out, "two", result, document);
    const tinygltf::Model written = loadWithTinyGltf(out / "two.gltf");
    ASSERT_EQ(written.meshes.size(), 2u) << "the second instance drew a copy of the mesh";
    EXPECT_EQ(written.nodes[0].mesh, 0);
    EXPECT_EQ(written.nodes[1].mesh, 1);
    EXPECT_EQ(written.lights.size(), 1u) << "the rest of the document is kept";
    expectUv1OnEveryVertex(out / "two.gltf", "two_lightmap.exr");
    // The file keeps its own winding: the mirrored node's triangle is still listed as 0, 1, 2 by position.
    const auto reloaded = GltfDocument::load(out / "two.gltf").sceneMeshes();
    ASSERT_EQ(reloaded.size(), 2u);
    for (std::size_t m = 0; m < 2; ++m)
        for (std::size_t k = 0; k < 3; ++k)
            EXPECT_EQ(reloaded[m].geometry.vertices[reloaded[m].geometry.indices[k]].position,
                      meshes[m].geometry.vertices[meshes[m].geometry.indices[k]].position);
}

TEST(LightmapGltf, ErrorsNameTheFileAndWhatIsWrong) {
    const fs::path folder = outputFolder("bad-documents");
    fs::create_directories(folder);
    auto errorOf = [&](const std::string& name, const std::string& json) {
        std::ofstream(folder / name) << json;
        try {
            GltfDocument::load(folder / name);
        } catch (const Error& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    const std::string lines = errorOf("lines.gltf", R"({"asset": {"version": "2.0"},
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 1}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 2, "type": "VEC3"}],
        "bufferViews": [{"buffer": 0, "byteLength": 24}],
        "buffers": [{"byteLength": 24, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAA"}]})");
    EXPECT_NE(lines.find("lines.gltf: mesh 0 primitive 0: mode 1 (LINES) is not supported"),
              std::string::npos)
        << lines;
    const std::string range = errorOf("range.gltf", R"({"asset": {"version": "2.0"},
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "accessors": [{"bufferView": 0, "byteOffset": 12, "componentType": 5126, "count": 2, "type": "VEC3"}],
        "bufferViews": [{"buffer": 0, "byteLength": 24}],
        "buffers": [{"byteLength": 24, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAA"}]})");
    EXPECT_NE(
        range.find(
            "range.gltf: mesh 0 primitive 0 POSITION (accessor 0): 2 elements from offset 12 need 36 bytes"),
        std::string::npos)
        << range;
    const std::string missing = [&] {
        try {
            GltfDocument::load(folder / "missing.gltf");
        } catch (const Error& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    }();
    EXPECT_EQ(missing, (folder / "missing.gltf").string() + ": no such file");
}

TEST(LightmapGltf, OutputsNeverReplaceTheirInput) {
    const fs::path input = writeTwoInstanceDocument(outputFolder("self"));
    const GltfDocument document = GltfDocument::load(input);
    const BakeResult result =
        bake(Scene{.meshes = document.sceneMeshes(), .lights = document.lights()}, smallBake(16, 64));
    EXPECT_THROW(writeBakeOutputs(input.parent_path(), "two", result, document), Error);
    EXPECT_FALSE(fs::exists(input.parent_path() / "two_lightmap.exr")) << "nothing was written";
}

} // namespace
} // namespace texgraph::lightmap

namespace texgraph::lightmap {
namespace {

// TEXCOORD_0 .. TEXCOORD_3 of a primitive reach the mesh's four UV sets.
TEST(LightmapGltf, FourTexcoordSetsReachTheFourUvSets) {
    const fs::path folder = outputFolder("four-uv-sets");
    fs::create_directories(folder);
    const float positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    float uvs[4][6];
    for (int set = 0; set < 4; ++set)
        for (int i = 0; i < 6; ++i)
            uvs[set][i] = static_cast<float>(10 * set + i) / 64.0f;
    std::ofstream bin(folder / "uv.bin", std::ios::binary);
    bin.write(reinterpret_cast<const char*>(positions), sizeof positions);
    bin.write(reinterpret_cast<const char*>(uvs), sizeof uvs);
    bin.close();
    std::string accessors = R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                                "min": [0, 0, 0], "max": [1, 1, 0]})";
    std::string views = R"({"buffer": 0, "byteOffset": 0, "byteLength": 36})";
    std::string attributes = R"("POSITION": 0)";
    for (int set = 0; set < 4; ++set) {
        accessors += ",{\"bufferView\": " + std::to_string(set + 1) +
                     ", \"componentType\": 5126, \"count\": 3, \"type\": \"VEC2\"}";
        views +=
            ",{\"buffer\": 0, \"byteOffset\": " + std::to_string(36 + 24 * set) + ", \"byteLength\": 24}";
        attributes += ",\"TEXCOORD_" + std::to_string(set) + "\": " + std::to_string(set + 1);
    }
    std::ofstream(folder / "uv.gltf")
        << R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {)" +
               attributes + R"(}}]}],
  "accessors": [)" +
               accessors + R"(], "bufferViews": [)" + views + R"(],
  "buffers": [{"byteLength": 132, "uri": "uv.bin"}]})";
    const auto meshes = GltfDocument::load(folder / "uv.gltf").sceneMeshes();
    ASSERT_EQ(meshes.size(), 1u);
    for (int set = 0; set < kUvSets; ++set)
        for (int v = 0; v < 3; ++v)
            EXPECT_EQ(uvSet(meshes[0].geometry.vertices[static_cast<std::size_t>(v)], set),
                      glm::vec2(uvs[set][2 * v], uvs[set][2 * v + 1]))
                << "TEXCOORD_" << set << " vertex " << v;
}

} // namespace
} // namespace texgraph::lightmap
