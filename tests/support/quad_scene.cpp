#include "quad_scene.hpp"

#include "gltf_builder.hpp"
#include "texgraph/image_io.hpp"

#include <cstdint>
#include <fstream>
#include <string>

namespace texgraph::testing {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path writeQuadScene(const fs::path& dir, const QuadScene& scene) {
    fs::create_directories(dir);
    const float positions[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    const float normals[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const float uvs[] = {0, 1, 1, 1, 1, 0, 0, 0};
    const std::uint16_t indices[] = {0, 1, 2, 0, 2, 3};
    std::string bin;
    for (const auto& [data, size] : {std::pair<const void*, std::size_t>{positions, sizeof positions},
                                     {normals, sizeof normals},
                                     {uvs, sizeof uvs},
                                     {indices, sizeof indices}})
        bin.append(static_cast<const char*>(data), size);
    std::ofstream(dir / "quad.bin", std::ios::binary) << bin;
    json document = {
        {"asset", {{"version", "2.0"}}},
        {"buffers", {{{"uri", "quad.bin"}, {"byteLength", bin.size()}}}},
        {"bufferViews",
         {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
          {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 48}},
          {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 32}},
          {{"buffer", 0}, {"byteOffset", 128}, {"byteLength", 12}}}},
        {"accessors",
         {{{"bufferView", 0},
           {"componentType", 5126},
           {"count", 4},
           {"type", "VEC3"},
           {"min", {-1, -1, 0}},
           {"max", {1, 1, 0}}},
          {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
          {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
          {{"bufferView", 3}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}},
        {"materials", scene.materials},
        {"meshes", json::array()},
        {"nodes", json::array()},
        {"scenes", {{{"nodes", json::array()}}}},
    };
    if (!scene.textures.empty()) document["textures"] = scene.textures;
    if (!scene.images.empty()) document["images"] = scene.images;
    for (const auto& [material, offset] : scene.quads) {
        const int index = static_cast<int>(document["meshes"].size());
        document["meshes"].push_back({{"primitives",
                                       {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}},
                                         {"indices", 3},
                                         {"material", material}}}}});
        document["nodes"].push_back({{"mesh", index}, {"translation", {offset.x, offset.y, offset.z}}});
        document["scenes"][0]["nodes"].push_back(index);
    }
    for (const auto& node : scene.extraNodes) {
        document["scenes"][0]["nodes"].push_back(document["nodes"].size());
        document["nodes"].push_back(node);
    }
    document.update(scene.extra);
    const fs::path file = dir / "scene.gltf";
    std::ofstream(file) << document.dump(1);
    return file;
}

fs::path writeVariantQuadScene(const fs::path& dir) {
    writeSolidImage(dir / "red.png", {1, 0, 0, 1});
    writeSolidImage(dir / "blue.png", {0, 0, 1, 1});
    GltfBuilder b;
    json& d = b.document();
    const int position = b.accessor<float>({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, 5126, "VEC3");
    const int uv = b.accessor<float>({0, 1, 1, 1, 1, 0, 0, 0}, 5126, "VEC2");
    const int indices = b.accessor<std::uint16_t>({0, 1, 2, 0, 2, 3}, 5123, "SCALAR");
    d["images"] = json::array({{{"uri", "red.png"}}, {{"uri", "blue.png"}}});
    d["textures"] = json::array({{{"source", 0}}, {{"source", 1}}});
    const auto textured = [](const char* name, int texture) {
        return json{{"name", name}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", texture}}}}}};
    };
    json grey = {{"name", "grey"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.5, 0.5, 1}}}}};
    d["materials"] = json::array({grey, textured("red", 0), textured("blue", 1)});
    json mappings = json::array({{{"material", 1}, {"variants", {0}}}, {{"material", 2}, {"variants", {1}}}});
    d["meshes"] = json::array(
        {{{"primitives",
           json::array({{{"attributes", {{"POSITION", position}, {"TEXCOORD_0", uv}}},
                         {"indices", indices},
                         {"material", 0},
                         {"extensions", {{"KHR_materials_variants", {{"mappings", mappings}}}}}}})}}});
    d["nodes"] = json::array({{{"mesh", 0}}});
    d["scenes"] = json::array({{{"nodes", {0}}}});
    d["extensionsUsed"] = {"KHR_materials_variants"};
    d["extensions"] = {
        {"KHR_materials_variants", {{"variants", json::array({{{"name", "red"}}, {{"name", "blue"}}})}}}};
    return b.write(dir);
}

QuadScene texturedQuadScene(const fs::path& dir) {
    writeSolidImage(dir / "base.png", {1, 0.5f, 0, 1});
    QuadScene scene;
    scene.images = {{{"uri", "base.png"}}};
    scene.textures = {{{"source", 0}}};
    scene.materials = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    scene.quads = {{0, {0, 0, 0}}};
    return scene;
}

void writeSolidImage(const fs::path& file, glm::vec4 color, int size) {
    fs::create_directories(file.parent_path());
    Image image(size, size, 4, ColorSpace::Srgb, Precision::U8);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            for (int c = 0; c < 4; ++c)
                image.at(x, y, c) = color[c];
    writeImage(file, image);
}

fs::path writeSky(const fs::path& file, int width, int height,
                  const std::function<glm::vec4(int, int)>& colorAt) {
    Image sky(width, height, 4, ColorSpace::Linear, Precision::F32);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::vec4 color = colorAt(x, y);
            for (int c = 0; c < 4; ++c)
                sky.at(x, y, c) = color[c];
        }
    fs::create_directories(file.parent_path());
    writeImage(file, sky);
    return file;
}

fs::path writeUniformSky(const fs::path& dir, float value) {
    return writeSky(dir / "sky.exr", 32, 16, [value](int, int) { return glm::vec4(glm::vec3(value), 1.0f); });
}

} // namespace texgraph::testing
