// Triangle meshes: the CPU form every generator and importer produces; gpu/gpu_mesh.hpp holds its device
// copy. One vertex layout for everything keeps pipelines interchangeable between meshes; unused attributes
// cost a few bytes.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace texgraph {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f}; // xyz tangent along +u, w handedness (bitangent = w * n x t)
    glm::vec2 uv0{0.0f};
    glm::vec2 uv1{0.0f};
    glm::vec4 color{1.0f};
    // The surface's derivatives by uv0 (the lecture's Ou and Ov), in object units per unit of u and v: what
    // bump mapping's geometry terms are made of. Zero where unknown (bump mapping then leaves the normal).
    glm::vec3 dPdu{0.0f};
    glm::vec3 dPdv{0.0f};
    // Two more texture-coordinate sets (glTF's TEXCOORD_2 and TEXCOORD_3, GL's glMultiTexCoord for further
    // units), after the others so that their offsets stay.
    glm::vec2 uv2{0.0f};
    glm::vec2 uv3{0.0f};
};

// The mesh's UV sets: 0 to 3 (kUvSets).
inline constexpr int kUvSets = 4;
inline glm::vec2& uvSet(Vertex& vertex, int set) {
    return set == 0 ? vertex.uv0 : set == 1 ? vertex.uv1 : set == 2 ? vertex.uv2 : vertex.uv3;
}
inline const glm::vec2& uvSet(const Vertex& vertex, int set) {
    return uvSet(const_cast<Vertex&>(vertex), set);
}

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices; // triangle list, counter-clockwise front faces
};

// A UV sphere centred at the origin: u runs around the +z axis, v from the north pole (0) to the south (1),
// so an equirectangular image appears upright.
MeshData makeUvSphere(float radius, int segments, int rings);
// A square in the z = 0 plane facing +z, from -half to +half. Texture coordinates run from uvMin at the
// top-left corner (-half, +half) to uvMax at the bottom-right, so v grows downwards like image rows and an
// image appears upright; values outside [0,1] exercise wrap modes. uv1 spans [0,1] over the same square.
MeshData makePlane(float half, glm::vec2 uvMin, glm::vec2 uvMax);
// A torus centred at the origin around the +z axis: a tube of `minorRadius` whose centre runs on the circle
// of `majorRadius` in the z = 0 plane. u runs around the +z axis (as on the sphere, tangent along +u); v runs
// once around the tube, from its top (v = 0, z = +minorRadius) over the outside (v = 0.25) to the bottom
// (0.5) and the inside (0.75), so v grows downwards on the outside, like image rows. Seams are duplicated:
// (majorSegments + 1) x (minorSegments + 1) vertices, 6 x majorSegments x minorSegments indices; uv1 = uv0.
// Throws texgraph::Error unless 0 < minorRadius < majorRadius and both segment counts are at least 3.
MeshData makeTorus(float majorRadius, float minorRadius, int majorSegments, int minorSegments);

// Sets dPdu and dPdv of every vertex from its triangles: per triangle the derivatives that map its uv0
// edges onto its position edges, averaged over the triangles at the vertex weighted by their area. A
// triangle whose uv0 has no area (all three the same, or in a line) contributes nothing; a vertex of such
// triangles only keeps zero. Unless `keepTangents`, also sets each tangent from them: dPdu made orthogonal
// to the normal, w = +1 or -1 as dPdv lies on the side of n x t or the other (glTF's handedness); a vertex
// without derivatives keeps its tangent.
void computeSurfaceDerivatives(MeshData& mesh, bool keepTangents = true);

} // namespace texgraph
