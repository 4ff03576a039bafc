// Small glTF scenes written by tests, so that the viewer's tests need no files from elsewhere: unit quads
// (2 x 2, facing +z, TEXCOORD_0 upright), each a node at its own offset with its own material, and solid
// images for them to reference.
#pragma once

#include <filesystem>
#include <functional>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

namespace texgraph::testing {

struct QuadScene {
    nlohmann::json materials = nlohmann::json::array();
    nlohmann::json textures = nlohmann::json::array();
    nlohmann::json images = nlohmann::json::array();
    std::vector<std::pair<int, glm::vec3>> quads;    // material, translation
    nlohmann::json extra = nlohmann::json::object(); // merged into the document (extensions, cameras, ...)
    nlohmann::json extraNodes = nlohmann::json::array(); // more root nodes (cameras)
};

// Writes dir/scene.gltf and dir/quad.bin; returns the .gltf.
std::filesystem::path writeQuadScene(const std::filesystem::path& dir, const QuadScene& scene);

// One quad whose material reads dir/base.png (written here, an orange 8x8) as its base colour.
QuadScene texturedQuadScene(const std::filesystem::path& dir);

// KHR_materials_variants: a quad (TEXCOORD_0, no normals) whose own material is grey (0.5) and whose variants
// "red" and "blue" read solid textures of those colours (dir/red.png, dir/blue.png). Returns the .gltf.
std::filesystem::path writeVariantQuadScene(const std::filesystem::path& dir);

// A size x size PNG of one sRGB colour.
void writeSolidImage(const std::filesystem::path& file, glm::vec4 color, int size = 8);

// An equirectangular sky of width x height texels (rows from the zenith down), linear RGBA32F, whose texel
// (x, y) is colorAt(x, y); written to `file`, which is returned.
std::filesystem::path writeSky(const std::filesystem::path& file, int width, int height,
                               const std::function<glm::vec4(int x, int y)>& colorAt);

// A uniform sky of radiance `value` (alpha 1), as a 32 x 16 equirectangular dir/sky.exr; returns its path.
std::filesystem::path writeUniformSky(const std::filesystem::path& dir, float value);

} // namespace texgraph::testing
