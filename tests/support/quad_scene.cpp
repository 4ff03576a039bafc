#include "quad_scene.hpp"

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

} // namespace texgraph::testing
