// Appending accessors to a glTF model: the data goes to the end of one buffer, in a buffer view of its own
// that starts on a 4-byte boundary, with every vertex attribute element on a 4-byte boundary as glTF
// requires (indices stay tightly packed, as glTF requires of them).
#pragma once

#include "gltf/gltf_accessor.hpp" // componentsOfType

#include <cstddef>
#include <tiny_gltf.h>
#include <vector>

namespace texgraph {

class GltfBufferWriter {
public:
    // Appends to `data`, which becomes buffer `buffer` of `model`.
    GltfBufferWriter(tinygltf::Model& model, std::vector<unsigned char>& data, int buffer)
        : model_(model), data_(data), buffer_(buffer) {}

    // `elements` holds `count` tightly packed elements of `elementSize` bytes. Returns the accessor's index.
    // min and max are computed from the data when `withBounds` (POSITION requires them).
    int add(const unsigned char* elements, std::size_t count, std::size_t elementSize, int componentType,
            int type, bool normalized, int target, bool withBounds);

private:
    tinygltf::Model& model_;
    std::vector<unsigned char>& data_;
    int buffer_;
};


} // namespace texgraph
