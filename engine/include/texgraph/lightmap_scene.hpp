// What the light-map baker works on: triangle meshes already in world space, and the lights. Importers
// (gltf_mesh_io.hpp) and the built-in scenes produce it; every mesh gets its own charts, and all of one
// mesh's charts land in one atlas, because a drawn primitive samples one light-map image.
#pragma once

#include "texgraph/lightmap_lights.hpp"
#include "texgraph/mesh.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace texgraph::lightmap {

struct SceneMesh {
    std::string name;  // for messages: "mesh \"Box\" primitive 0 (node 1)"
    MeshData geometry; // world space; a vertex normal of zero length means "use the face normal"
    // The material's texture files where the document has them as external images (else empty): the base
    // colour, the tangent-space normal map in glTF's convention with its scale, and the emission.
    std::filesystem::path baseColorTexture;
    std::filesystem::path normalTexture;
    float normalScale = 1.0f;
    std::filesystem::path emissiveTexture;
    // What the surface does with light beyond receiving it, in linear RGB: the fraction of its irradiance
    // it reflects diffusely, which the bake's bounces carry on (glTF: baseColorFactor × (1 − metallic) ×
    // the base colour texture's mean), and the radiance it emits from its front face, which makes it an
    // area light (glTF: emissiveFactor × KHR_materials_emissive_strength × the emissive texture's mean).
    // Zero albedo absorbs everything, as every surface did before bounces.
    glm::dvec3 albedo{0.0};
    glm::dvec3 emission{0.0};
};

struct Scene {
    std::vector<SceneMesh> meshes;
    LightSet lights;
};

// The area of the scene's triangles that have a surface (finite, not degenerate: the ones the bake charts).
double surfaceArea(const Scene& scene);

// Scenes defined in code, in metres with y up:
//   plane-point  a 4 x 4 m floor at y = 0 under a point light 2 m above its centre
//   room         a 8 x 8 m floor, three 3 m walls (open front, no ceiling) and a 1.5 m box near the
//                middle, lit by a point light, a spot light and a directional light through the open top;
//                the box shadows the floor; the floor reflects 50 %, the walls 70 %, the box 60 %
//   cornell-box  a closed 2 m box (floor, ceiling and back wall white at 0.75, left wall red, right wall
//                green, front wall white, all facing in) lit only by a 0.5 x 0.5 m emissive square just
//                under the ceiling's centre, facing down, of radiance 10: the light bouncing off the
//                coloured walls tints the floor
//   furnace      a closed 2 m box, every wall facing in, emitting radiance 1 and reflecting 50 %: the
//                irradiance everywhere is π × (1 + 0.5 + ... + 0.5^N) with N bounces, π / (1 − 0.5)
//                in the limit
// Throws texgraph::Error for an unknown name, listing the known ones.
Scene builtinScene(std::string_view name);
std::vector<std::string> builtinSceneNames();

// The triangles of an axis-aligned box (24 vertices, outward normals), and of a rectangle spanned from
// `corner` by `edgeU` and `edgeV`, facing edgeU x edgeV, split into `divisions` x `divisions` quads.
MeshData makeBox(const glm::vec3& minCorner, const glm::vec3& maxCorner);
MeshData makeQuad(const glm::vec3& corner, const glm::vec3& edgeU, const glm::vec3& edgeV, int divisions = 1);

} // namespace texgraph::lightmap
