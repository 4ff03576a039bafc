#include "gltf/gltf_buffer_writer.hpp"

#include "gltf/gltf_accessor.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

namespace texgraph {
namespace {

double component(const unsigned char* at, int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return static_cast<std::int8_t>(at[0]);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return at[0];
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t v;
        std::memcpy(&v, at, 2);
        return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, at, 2);
        return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t v;
        std::memcpy(&v, at, 4);
        return v;
    }
    default: {
        float v;
        std::memcpy(&v, at, 4);
        return v;
    }
    }
}

} // namespace

int GltfBufferWriter::add(const unsigned char* elements, std::size_t count, std::size_t elementSize,
                          int componentType, int type, bool normalized, int target, bool withBounds) {
    // Vertex attributes start every element on a 4-byte boundary; indices must be tightly packed.
    const std::size_t stride =
        target == TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER ? elementSize : (elementSize + 3) / 4 * 4;
    data_.resize((data_.size() + 3) / 4 * 4, 0);
    tinygltf::BufferView view;
    view.buffer = buffer_;
    view.byteOffset = data_.size();
    view.byteLength = count * stride;
    view.byteStride = stride != elementSize ? stride : 0;
    view.target = target;
    data_.resize(data_.size() + count * stride, 0);
    for (std::size_t i = 0; i < count; ++i)
        std::memcpy(data_.data() + view.byteOffset + i * stride, elements + i * elementSize, elementSize);

    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model_.bufferViews.size());
    accessor.byteOffset = 0;
    accessor.componentType = componentType;
    accessor.type = type;
    accessor.normalized = normalized;
    accessor.count = count;
    const int components = componentsOfType(type);
    const std::size_t size = componentSize(componentType);
    if (withBounds && count > 0) {
        accessor.minValues.assign(static_cast<std::size_t>(components), std::numeric_limits<double>::max());
        accessor.maxValues.assign(static_cast<std::size_t>(components),
                                  std::numeric_limits<double>::lowest());
        for (std::size_t i = 0; i < count; ++i)
            for (int c = 0; c < components; ++c) {
                const double value =
                    component(elements + i * elementSize + static_cast<std::size_t>(c) * size, componentType);
                accessor.minValues[static_cast<std::size_t>(c)] =
                    std::min(accessor.minValues[static_cast<std::size_t>(c)], value);
                accessor.maxValues[static_cast<std::size_t>(c)] =
                    std::max(accessor.maxValues[static_cast<std::size_t>(c)], value);
            }
    }
    model_.bufferViews.push_back(view);
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
}

} // namespace texgraph
