#include "gltf/gltf_accessor.hpp"

#include "texgraph/error.hpp"

#include <algorithm>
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

struct ComponentRule {
    int componentType;
    bool normalized;
};

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT, kByte = TINYGLTF_COMPONENT_TYPE_BYTE,
              kUByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, kShort = TINYGLTF_COMPONENT_TYPE_SHORT,
              kUShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;

struct UseRules {
    std::vector<ComponentRule> core;      // glTF 2.0, section 3.7.2.1 and the animation section
    std::vector<ComponentRule> quantized; // added by KHR_mesh_quantization
};

// The one table of which component types each use accepts.
const UseRules& rulesOf(AccessorUse use) {
    static const std::vector<ComponentRule> floatOnly{{kFloat, false}};
    static const std::vector<ComponentRule> floatOrUnorm{{kFloat, false}, {kUByte, true}, {kUShort, true}};
    static const std::vector<ComponentRule> snorm{{kByte, true}, {kShort, true}};
    static const UseRules rules[] = {
        // Position
        {floatOnly,
         {{kByte, false},
          {kByte, true},
          {kUByte, false},
          {kUByte, true},
          {kShort, false},
          {kShort, true},
          {kUShort, false},
          {kUShort, true}}},
        {floatOnly, snorm}, // Normal
        {floatOnly, snorm}, // Tangent
        // TexCoord
        {floatOrUnorm,
         {{kByte, false}, {kByte, true}, {kUByte, false}, {kShort, false}, {kShort, true}, {kUShort, false}}},
        {floatOrUnorm, {}}, // Color
        {floatOrUnorm, {}}, // JointWeights
        // MorphPosition
        {floatOnly, {{kByte, false}, {kByte, true}, {kShort, false}, {kShort, true}}},
        {floatOnly, snorm}, // MorphDirection
        {floatOnly, {}},    // KeyTimes
        {floatOnly, {}},    // KeyValues
        // KeyNormalized
        {{{kFloat, false}, {kByte, true}, {kUByte, true}, {kShort, true}, {kUShort, true}}, {}},
        {floatOnly, {}}, // Matrix
    };
    return rules[static_cast<std::size_t>(use)];
}

bool usesQuantization(const tinygltf::Model& model) {
    for (const auto& extension : model.extensionsUsed)
        if (extension == "KHR_mesh_quantization") return true;
    return false;
}

std::string componentName(const ComponentRule& rule) {
    const char* name = rule.componentType == kFloat    ? "float"
                       : rule.componentType == kUByte  ? "unsigned byte"
                       : rule.componentType == kUShort ? "unsigned short"
                       : rule.componentType == kByte   ? "byte"
                                                       : "short";
    return std::string(name) + (rule.normalized ? " (normalized)" : "");
}

std::string typeName(int components) {
    switch (components) {
    case 1:
        return "SCALAR";
    case 16:
        return "MAT4";
    default:
        return "VEC" + std::to_string(components);
    }
}

// One component as glTF defines its value: floats as stored, integers as their value, normalized integers
// mapped to [0, 1] or [-1, 1].
float componentValue(const AccessorView& view, std::size_t i, int c, const std::string& what) {
    const unsigned char* at = view.element(i);
    switch (view.componentType) {
    case kFloat:
        return finiteFloat(at + 4 * c, what, i, c);
    case kUByte:
        return view.normalized ? static_cast<float>(at[c]) / 255.0f : static_cast<float>(at[c]);
    case kUShort: {
        const auto value = static_cast<float>(load<std::uint16_t>(at + 2 * c));
        return view.normalized ? value / 65535.0f : value;
    }
    case kByte: {
        const auto value = static_cast<float>(load<std::int8_t>(at + c));
        return view.normalized ? std::max(value / 127.0f, -1.0f) : value;
    }
    default: { // short
        const auto value = static_cast<float>(load<std::int16_t>(at + 2 * c));
        return view.normalized ? std::max(value / 32767.0f, -1.0f) : value;
    }
    }
}

} // namespace

std::vector<float> readFloats(const tinygltf::Model& model, int accessor, AccessorUse use, int components,
                              const std::string& what) {
    const AccessorView view = accessorView(model, accessor, what);
    const UseRules& rules = rulesOf(use);
    const bool quantized = usesQuantization(model);
    const auto allowed = [&](const ComponentRule& rule) {
        return rule.componentType == view.componentType && rule.normalized == view.normalized;
    };
    const bool ok = std::any_of(rules.core.begin(), rules.core.end(), allowed) ||
                    (quantized && std::any_of(rules.quantized.begin(), rules.quantized.end(), allowed));
    if (view.components != components || !ok) {
        std::string expected;
        for (const auto& rule : rules.core)
            expected += (expected.empty() ? "" : ", ") + componentName(rule);
        if (quantized)
            for (const auto& rule : rules.quantized)
                expected += ", " + componentName(rule);
        std::string message =
            what + ": expected " + typeName(components) + " of " + expected + ", got " + describe(view);
        if (!quantized && view.components == components &&
            std::any_of(rules.quantized.begin(), rules.quantized.end(), allowed))
            message += " (allowed only with KHR_mesh_quantization, which the file does not use)";
        throw Error(message);
    }
    std::vector<float> values(view.count * static_cast<std::size_t>(components));
    for (std::size_t i = 0; i < view.count; ++i)
        for (int c = 0; c < components; ++c)
            values[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
                componentValue(view, i, c, what);
    return values;
}

namespace {

template <int N>
std::vector<glm::vec<N, float>> readVectors(const tinygltf::Model& model, int accessor, AccessorUse use,
                                            const std::string& what) {
    const std::vector<float> values = readFloats(model, accessor, use, N, what);
    std::vector<glm::vec<N, float>> vectors(values.size() / N);
    for (std::size_t i = 0; i < vectors.size(); ++i)
        for (int c = 0; c < N; ++c)
            vectors[i][c] = values[i * N + static_cast<std::size_t>(c)];
    return vectors;
}

} // namespace

std::vector<glm::vec3> readVec3(const tinygltf::Model& model, int accessor, AccessorUse use,
                                const std::string& what) {
    return readVectors<3>(model, accessor, use, what);
}

std::vector<glm::vec4> readVec4(const tinygltf::Model& model, int accessor, AccessorUse use,
                                const std::string& what) {
    return readVectors<4>(model, accessor, use, what);
}

std::vector<glm::vec2> readTexCoords(const tinygltf::Model& model, int accessor, const std::string& what) {
    return readVectors<2>(model, accessor, AccessorUse::TexCoord, what);
}

std::vector<glm::vec4> readColors(const tinygltf::Model& model, int accessor, const std::string& what) {
    const AccessorView view = accessorView(model, accessor, what);
    if (view.components == 3) {
        std::vector<glm::vec4> colors;
        for (const glm::vec3& c : readVectors<3>(model, accessor, AccessorUse::Color, what))
            colors.emplace_back(c, 1.0f);
        return colors;
    }
    return readVectors<4>(model, accessor, AccessorUse::Color, what);
}

std::vector<glm::u16vec4> readJoints(const tinygltf::Model& model, int accessor, const std::string& what) {
    const AccessorView view = accessorView(model, accessor, what);
    if (view.components != 4 || view.normalized ||
        (view.componentType != kUByte && view.componentType != kUShort))
        throw Error(what + ": expected VEC4 of unsigned byte or unsigned short, got " + describe(view));
    std::vector<glm::u16vec4> joints(view.count);
    for (std::size_t i = 0; i < view.count; ++i)
        for (int c = 0; c < 4; ++c)
            joints[i][c] = view.componentType == kUByte ? view.element(i)[c]
                                                        : load<std::uint16_t>(view.element(i) + 2 * c);
    return joints;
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
