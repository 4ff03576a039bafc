// Reading glTF accessors with every range checked, since a file's offsets and counts are not to be
// trusted: an accessor that reaches past its buffer view or buffer is an error naming it, never a read out
// of bounds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace texgraph {

struct AccessorView {
    const unsigned char* data = nullptr; // the first element
    std::size_t stride = 0;              // bytes from one element to the next
    std::size_t count = 0;
    std::size_t elementSize = 0; // bytes of one element
    int componentType = 0;
    int components = 0;
    bool normalized = false;

    const unsigned char* element(std::size_t i) const { return data + i * stride; }
};

// `what` names the accessor in messages ("BoxTextured.gltf: mesh 0 primitive 0 POSITION").
AccessorView accessorView(const tinygltf::Model& model, int accessor, const std::string& what);

// Float VEC3 (POSITION, NORMAL).
std::vector<glm::vec3> readVec3(const tinygltf::Model& model, int accessor, const std::string& what);
// VEC2 of floats, or of normalized unsigned bytes or shorts (TEXCOORD_n).
std::vector<glm::vec2> readTexCoords(const tinygltf::Model& model, int accessor, const std::string& what);
// Float VEC4 (TANGENT: xyz and the handedness w).
std::vector<glm::vec4> readVec4(const tinygltf::Model& model, int accessor, const std::string& what);
// VEC3 or VEC4 of floats, or of normalized unsigned bytes or shorts (COLOR_n); VEC3 gets alpha 1.
std::vector<glm::vec4> readColors(const tinygltf::Model& model, int accessor, const std::string& what);
// SCALAR unsigned byte, short or int; every index below `vertexCount`.
std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int accessor, std::size_t vertexCount,
                                       const std::string& what);

std::size_t componentSize(int componentType); // 0 for an unknown type

// Components per element of a glTF accessor type: SCALAR 1 ... MAT4 16; 0 for an unknown type.
int componentsOfType(int type);

} // namespace texgraph
