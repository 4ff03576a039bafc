// The scenes texgraph-bake knows by name: small enough to bake in a moment, and each shows what a light map
// holds.
#include "texgraph/error.hpp"
#include "texgraph/lightmap_scene.hpp"

#include <cmath>

namespace texgraph::lightmap {
namespace {

void append(MeshData& to, const MeshData& from) {
    const auto base = static_cast<std::uint32_t>(to.vertices.size());
    to.vertices.insert(to.vertices.end(), from.vertices.begin(), from.vertices.end());
    for (std::uint32_t index : from.indices)
        to.indices.push_back(base + index);
}

Scene planePoint() {
    Scene scene;
    scene.meshes.push_back({"floor", makeQuad({-2, 0, 2}, {4, 0, 0}, {0, 0, -4})});
    scene.lights.lights.push_back(
        PointLight{.position = {0, 2, 0}, .color = glm::dvec3(1.0), .intensity = 10});
    return scene;
}

Scene room() {
    Scene scene;
    scene.meshes.push_back({.name = "floor",
                            .geometry = makeQuad({-4, 0, 4}, {8, 0, 0}, {0, 0, -8}, 4),
                            .albedo = glm::dvec3(0.5)});
    MeshData walls = makeQuad({-4, 0, -4}, {8, 0, 0}, {0, 3, 0}, 2); // back, facing +z
    append(walls, makeQuad({-4, 0, 4}, {0, 0, -8}, {0, 3, 0}, 2));   // left, facing +x
    append(walls, makeQuad({4, 0, -4}, {0, 0, 8}, {0, 3, 0}, 2));    // right, facing -x
    scene.meshes.push_back({.name = "walls", .geometry = walls, .albedo = glm::dvec3(0.7)});
    scene.meshes.push_back({.name = "box",
                            .geometry = makeBox({-1.0f, 0.0f, -1.0f}, {0.5f, 1.5f, 0.5f}),
                            .albedo = glm::dvec3(0.6)});
    scene.lights.lights = {
        PointLight{.position = {2.0, 2.5, 1.5}, .color = {1.0, 0.95, 0.85}, .intensity = 6.0},
        SpotLight{.position = {-3.0, 2.8, 3.0},
                  .direction = glm::dvec3(-1.5, 0.0, -1.0) - glm::dvec3(-3.0, 2.8, 3.0),
                  .innerConeDegrees = 15.0,
                  .outerConeDegrees = 25.0,
                  .color = {0.6, 0.8, 1.0},
                  .intensity = 25.0},
        DirectionalLight{.direction = {0.35, -1.0, -0.45}, .color = {1.0, 0.9, 0.7}, .irradiance = 1.0},
    };
    return scene;
}

// The six walls of the cube [-1, 1]³ facing in, one mesh each, in the order floor, ceiling, back, front,
// left, right; `divisions` quads per side.
std::vector<MeshData> inwardBox(int divisions) {
    return {
        makeQuad({-1, -1, 1}, {2, 0, 0}, {0, 0, -2}, divisions), // floor, facing +y
        makeQuad({-1, 1, -1}, {2, 0, 0}, {0, 0, 2}, divisions),  // ceiling, facing -y
        makeQuad({-1, -1, -1}, {2, 0, 0}, {0, 2, 0}, divisions), // back, facing +z
        makeQuad({1, -1, 1}, {-2, 0, 0}, {0, 2, 0}, divisions),  // front, facing -z
        makeQuad({-1, -1, 1}, {0, 0, -2}, {0, 2, 0}, divisions), // left, facing +x
        makeQuad({1, -1, -1}, {0, 0, 2}, {0, 2, 0}, divisions),  // right, facing -x
    };
}

Scene cornellBox() {
    const std::vector<MeshData> walls = inwardBox(4);
    const glm::dvec3 white(0.75), red(0.63, 0.065, 0.05), green(0.14, 0.45, 0.091);
    const char* names[] = {"floor", "ceiling", "back wall", "front wall", "left wall", "right wall"};
    const glm::dvec3 albedos[] = {white, white, white, white, red, green};
    Scene scene;
    for (std::size_t i = 0; i < walls.size(); ++i)
        scene.meshes.push_back({.name = names[i], .geometry = walls[i], .albedo = albedos[i]});
    // The light: 0.5 x 0.5 m, 1 cm under the ceiling, facing down; it reflects nothing.
    scene.meshes.push_back({.name = "light",
                            .geometry = makeQuad({-0.25f, 0.99f, -0.25f}, {0.5f, 0, 0}, {0, 0, 0.5f}),
                            .emission = glm::dvec3(10.0)});
    return scene;
}

Scene furnace() {
    Scene scene;
    const char* names[] = {"floor", "ceiling", "back wall", "front wall", "left wall", "right wall"};
    const std::vector<MeshData> walls = inwardBox(2);
    for (std::size_t i = 0; i < walls.size(); ++i)
        scene.meshes.push_back(
            {.name = names[i], .geometry = walls[i], .albedo = glm::dvec3(0.5), .emission = glm::dvec3(1.0)});
    return scene;
}

} // namespace

MeshData makeQuad(const glm::vec3& corner, const glm::vec3& edgeU, const glm::vec3& edgeV, int divisions) {
    if (divisions < 1) throw Error("makeQuad: divisions must be at least 1");
    MeshData mesh;
    const glm::vec3 normal = glm::normalize(glm::cross(edgeU, edgeV));
    const glm::vec3 tangent = glm::normalize(edgeU);
    for (int j = 0; j <= divisions; ++j)
        for (int i = 0; i <= divisions; ++i) {
            const float s = static_cast<float>(i) / static_cast<float>(divisions);
            const float t = static_cast<float>(j) / static_cast<float>(divisions);
            Vertex vertex;
            vertex.position = corner + s * edgeU + t * edgeV;
            vertex.normal = normal;
            vertex.tangent = glm::vec4(tangent, -1.0f); // +v runs against image rows, as on makePlane
            vertex.uv0 = {s, 1.0f - t};
            mesh.vertices.push_back(vertex);
        }
    const auto row = static_cast<std::uint32_t>(divisions + 1);
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(divisions); ++j)
        for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(divisions); ++i) {
            const std::uint32_t a = j * row + i, b = a + 1, c = a + row, d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c}); // counter-clockwise about the normal
        }
    return mesh;
}

MeshData makeBox(const glm::vec3& minCorner, const glm::vec3& maxCorner) {
    const glm::vec3 size = maxCorner - minCorner;
    const glm::vec3 dx(size.x, 0, 0), dy(0, size.y, 0), dz(0, 0, size.z);
    MeshData box;
    append(box, makeQuad({maxCorner.x, minCorner.y, minCorner.z}, dy, dz)); // +x
    append(box, makeQuad(minCorner, dz, dy));                               // -x
    append(box, makeQuad({minCorner.x, maxCorner.y, minCorner.z}, dz, dx)); // +y
    append(box, makeQuad(minCorner, dx, dz));                               // -y
    append(box, makeQuad({minCorner.x, minCorner.y, maxCorner.z}, dx, dy)); // +z
    append(box, makeQuad(minCorner, dy, dx));                               // -z
    return box;
}

std::vector<std::string> builtinSceneNames() {
    return {"plane-point", "room", "cornell-box", "furnace"};
}

Scene builtinScene(std::string_view name) {
    if (name == "plane-point") return planePoint();
    if (name == "room") return room();
    if (name == "cornell-box") return cornellBox();
    if (name == "furnace") return furnace();
    std::string known;
    for (const auto& candidate : builtinSceneNames())
        known += (known.empty() ? "" : ", ") + candidate;
    throw Error("unknown built-in scene \"" + std::string(name) + "\" (known: " + known + ")");
}

} // namespace texgraph::lightmap
