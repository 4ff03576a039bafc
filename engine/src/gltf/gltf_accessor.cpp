#include "gltf/gltf_accessor.hpp"

#include "texgraph/error.hpp"

#include <cmath>
#include <cstring>
#include <limits>

namespace texgraph {
namespace {

std::string describe(const AccessorView& view) {
    static const char* const names[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
    const char* type = view.components >= 1 && view.components <= 4 ? names[view.components] : "matrix";
    const char* component = view.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT            ? "float"
                            : view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE  ? "unsigned byte"
                            : view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? "unsigned short"
                            : view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? "unsigned int"
                            : view.componentType == TINYGLTF_COMPONENT_TYPE_BYTE           ? "byte"
                                                                                           : "short";
    return std::string(type) + " of " + component + (view.normalized ? " (normalized)" : "");
}

template <typename T>
T load(const unsigned char* at) {
    T value;
    std::memcpy(&value, at, sizeof value); // buffers need not be aligned for T
    return value;
}

} // namespace

std::size_t componentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0;
    }
}

AccessorView accessorView(const tinygltf::Model& model, int index, const std::string& what) {
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
        throw Error(what + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(index)];
    const std::string name = what + " (accessor " + std::to_string(index) + ")";
    if (accessor.sparse.isSparse) throw Error(name + ": sparse accessors are not supported");
    AccessorView view;
    view.componentType = accessor.componentType;
    view.components = componentsOfType(accessor.type);
    view.normalized = accessor.normalized;
    const std::size_t size = componentSize(accessor.componentType);
    if (size == 0 || view.components == 0) throw Error(name + ": unknown component type or element type");
    view.elementSize = size * static_cast<std::size_t>(view.components);
    view.count = accessor.count;
    if (accessor.bufferView < 0)
        throw Error(name + ": has no buffer view (glTF reads that as all zeros, which cannot be baked)");
    if (static_cast<std::size_t>(accessor.bufferView) >= model.bufferViews.size())
        throw Error(name + ": buffer view " + std::to_string(accessor.bufferView) + " does not exist");
    const tinygltf::BufferView& bufferView = model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
    if (bufferView.buffer < 0 || static_cast<std::size_t>(bufferView.buffer) >= model.buffers.size())
        throw Error(name + ": buffer " + std::to_string(bufferView.buffer) + " does not exist");
    const tinygltf::Buffer& buffer = model.buffers[static_cast<std::size_t>(bufferView.buffer)];
    if (bufferView.byteOffset > buffer.data.size() ||
        bufferView.byteLength > buffer.data.size() - bufferView.byteOffset)
        throw Error(name + ": buffer view " + std::to_string(accessor.bufferView) + " (offset " +
                    std::to_string(bufferView.byteOffset) + ", length " +
                    std::to_string(bufferView.byteLength) + ") reaches past the end of buffer " +
                    std::to_string(bufferView.buffer) + " (" + std::to_string(buffer.data.size()) +
                    " bytes)");
    view.stride = bufferView.byteStride > 0 ? bufferView.byteStride : view.elementSize;
    if (view.stride < view.elementSize)
        throw Error(name + ": byte stride " + std::to_string(view.stride) + " is smaller than an element (" +
                    std::to_string(view.elementSize) + " bytes)");
    if (view.count > 0) {
        const std::size_t limit = std::numeric_limits<std::size_t>::max() / 2;
        const bool overflow = view.count > limit / view.stride || accessor.byteOffset > limit;
        const std::size_t needed =
            overflow ? limit : accessor.byteOffset + view.stride * (view.count - 1) + view.elementSize;
        if (overflow || needed > bufferView.byteLength)
            throw Error(name + ": " + std::to_string(view.count) + " elements from offset " +
                        std::to_string(accessor.byteOffset) + " need " + std::to_string(needed) +
                        " bytes, but its buffer view has " + std::to_string(bufferView.byteLength));
    }
    view.data = buffer.data.data() + bufferView.byteOffset + accessor.byteOffset;
    return view;
}

namespace {

// A float of a position, normal or coordinate: NaN or infinity there would spread through bounds, charts
// and every pixel drawn, so it is an error naming the element.
float finiteFloat(const unsigned char* at, const std::string& what, std::size_t element, int component) {
    const float value = load<float>(at);
    if (!std::isfinite(value))
        throw Error(what + ": element " + std::to_string(element) + " component " +
                    std::to_string(component) + " is " + (std::isnan(value) ? "NaN" : "infinite"));
    return value;
}

// One component of an attribute stored as float or as normalized unsigned byte or short (the caller has
// checked which).
float floatOrUnorm(const AccessorView& view, std::size_t i, int c, const std::string& what) {
    const unsigned char* at = view.element(i);
    if (view.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) return finiteFloat(at + 4 * c, what, i, c);
    if (view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE)
        return static_cast<float>(at[c]) / 255.0f;
    return static_cast<float>(load<std::uint16_t>(at + 2 * c)) / 65535.0f;
}

} // namespace

namespace {

// N floats per element, every one finite.
template <int N>
std::vector<glm::vec<N, float>> readFloatVectors(const tinygltf::Model& model, int accessor,
                                                 const std::string& what) {
    const AccessorView view = accessorView(model, accessor, what);
    if (view.components != N || view.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
        throw Error(what + ": expected VEC" + std::to_string(N) + " of float, got " + describe(view));
    std::vector<glm::vec<N, float>> values(view.count);
    for (std::size_t i = 0; i < view.count; ++i)
        for (int c = 0; c < N; ++c)
            values[i][c] = finiteFloat(view.element(i) + 4 * c, what, i, c);
    return values;
}

} // namespace

std::vector<glm::vec3> readVec3(const tinygltf::Model& model, int accessor, const std::string& what) {
    return readFloatVectors<3>(model, accessor, what);
}

std::vector<glm::vec4> readVec4(const tinygltf::Model& model, int accessor, const std::string& what) {
    return readFloatVectors<4>(model, accessor, what);
}

std::vector<glm::vec4> readColors(const tinygltf::Model& model, int accessor, const std::string& what) {
    const AccessorView view = accessorView(model, accessor, what);
    const bool isFloat = view.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
    const bool isUnorm = view.normalized && (view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                             view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    if ((view.components != 3 && view.components != 4) || !(isFloat || isUnorm))
        throw Error(what + ": expected VEC3 or VEC4 of float or of normalized unsigned byte or short, got " +
                    describe(view));
    std::vector<glm::vec4> values(view.count, glm::vec4(1.0f));
    for (std::size_t i = 0; i < view.count; ++i)
        for (int c = 0; c < view.components; ++c)
            values[i][c] = floatOrUnorm(view, i, c, what);
    return values;
}

std::vector<glm::vec2> readTexCoords(const tinygltf::Model& model, int accessor, const std::string& what) {
    const AccessorView view = accessorView(model, accessor, what);
    const bool isFloat = view.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
    const bool isUnorm = view.normalized && (view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                             view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    if (view.components != 2 || !(isFloat || isUnorm))
        throw Error(what + ": expected VEC2 of float or of normalized unsigned byte or short, got " +
                    describe(view));
    std::vector<glm::vec2> values(view.count);
    for (std::size_t i = 0; i < view.count; ++i)
        for (int c = 0; c < 2; ++c)
            values[i][c] = floatOrUnorm(view, i, c, what);
    return values;
}

std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int accessor, std::size_t vertexCount,
                                       const std::string& what) {
    const AccessorView view = accessorView(model, accessor, what);
    if (view.components != 1 || !(view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                  view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                                  view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        throw Error(what + ": expected SCALAR of unsigned byte, short or int, got " + describe(view));
    std::vector<std::uint32_t> indices(view.count);
    for (std::size_t i = 0; i < view.count; ++i) {
        const unsigned char* at = view.element(i);
        const std::uint32_t index = view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? at[0]
                                    : view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
                                        ? load<std::uint16_t>(at)
                                        : load<std::uint32_t>(at);
        if (index >= vertexCount)
            throw Error(what + ": index " + std::to_string(index) + " at position " + std::to_string(i) +
                        " is out of range (" + std::to_string(vertexCount) + " vertices)");
        indices[i] = index;
    }
    return indices;
}

int componentsOfType(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return 1;
    case TINYGLTF_TYPE_VEC2:
        return 2;
    case TINYGLTF_TYPE_VEC3:
        return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2:
        return 4;
    case TINYGLTF_TYPE_MAT3:
        return 9;
    case TINYGLTF_TYPE_MAT4:
        return 16;
    default:
        return 0;
    }
}

} // namespace texgraph
