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

// What an accessor's values are for: each use has the component types glTF 2.0 allows for it, and more
// where the file uses KHR_mesh_quantization (one table, in gltf_accessor.cpp). Integer types are read as
// their values, normalized ones as glTF defines (c / 255, max(c / 127, -1), ...).
enum class AccessorUse {
    Position,
    Normal,
    Tangent,
    TexCoord,
    Color,
    JointWeights,
    MorphPosition,  // a morph target's POSITION displacement
    MorphDirection, // a morph target's NORMAL or TANGENT displacement
    KeyTimes,       // an animation sampler's input
    KeyValues,      // an animation sampler's output for translation or scale
    KeyNormalized,  // an animation sampler's output for rotation or weights
    Matrix,         // a skin's inverse bind matrices
};

// Every value of an accessor of `components` components (1 for SCALAR ... 16 for MAT4) as floats, in order,
// each finite. Throws naming `what` when the accessor's type is not one `use` allows.
std::vector<float> readFloats(const tinygltf::Model& model, int accessor, AccessorUse use, int components,
                              const std::string& what);
std::vector<glm::vec3> readVec3(const tinygltf::Model& model, int accessor, AccessorUse use,
                                const std::string& what);
// VEC4 (TANGENT: xyz and the handedness w; WEIGHTS_n).
std::vector<glm::vec4> readVec4(const tinygltf::Model& model, int accessor, AccessorUse use,
                                const std::string& what);
std::vector<glm::vec2> readTexCoords(const tinygltf::Model& model, int accessor, const std::string& what);
// VEC3 or VEC4 (COLOR_n); VEC3 gets alpha 1.
std::vector<glm::vec4> readColors(const tinygltf::Model& model, int accessor, const std::string& what);
// VEC4 of unsigned byte or short (JOINTS_n).
std::vector<glm::u16vec4> readJoints(const tinygltf::Model& model, int accessor, const std::string& what);
// SCALAR unsigned byte, short or int; every index below `vertexCount`.
std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int accessor, std::size_t vertexCount,
                                       const std::string& what);

std::size_t componentSize(int componentType); // 0 for an unknown type

// Components per element of a glTF accessor type: SCALAR 1 ... MAT4 16; 0 for an unknown type.
int componentsOfType(int type);

} // namespace texgraph
