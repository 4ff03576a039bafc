// KHR_draco_mesh_compression decoded with Google's Draco library (Debian's libdraco): each compressed
// primitive's buffer view is decoded, and its attributes and indices are written, in their accessors' own
// component types, to a buffer of their own, to which the accessors are pointed. Everything after the
// reader (range checks, quantization rules, the viewer and the baker) then reads them like any other.
#include "gltf/gltf_draco.hpp"

#include "gltf/gltf_accessor.hpp"
#include "texgraph/error.hpp"

#include <cstring>
#include <draco/compression/decode.h>

namespace texgraph {
namespace {

template <typename T>
void appendValues(const draco::PointAttribute& attribute, std::size_t points, int components,
                  std::vector<unsigned char>& out) {
    std::vector<T> value(static_cast<std::size_t>(components));
    for (std::size_t p = 0; p < points; ++p) {
        if (!attribute.ConvertValue<T>(
                attribute.mapped_index(draco::PointIndex(static_cast<std::uint32_t>(p))),
                static_cast<std::int8_t>(components), value.data()))
            throw Error("cannot convert the decoded values to the accessor's component type");
        const auto* bytes = reinterpret_cast<const unsigned char*>(value.data());
        out.insert(out.end(), bytes, bytes + value.size() * sizeof(T));
    }
}

// Appends the decoded values of `attribute` in the component type `componentType`.
void appendAttribute(const draco::PointAttribute& attribute, std::size_t points, int components,
                     int componentType, std::vector<unsigned char>& out) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return appendValues<float>(attribute, points, components, out);
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return appendValues<std::int8_t>(attribute, points, components, out);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return appendValues<std::uint8_t>(attribute, points, components, out);
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        return appendValues<std::int16_t>(attribute, points, components, out);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return appendValues<std::uint16_t>(attribute, points, components, out);
    default:
        return appendValues<std::uint32_t>(attribute, points, components, out);
    }
}

struct Decoded {
    std::size_t offset, length;
};

// The bytes of a buffer view, range-checked.
std::pair<const unsigned char*, std::size_t> viewBytes(const tinygltf::Model& model, int view,
                                                       const std::string& at) {
    if (view < 0 || view >= static_cast<int>(model.bufferViews.size()))
        throw Error(at + ".bufferView: buffer view " + std::to_string(view) + " does not exist");
    const auto& bufferView = model.bufferViews[static_cast<std::size_t>(view)];
    if (bufferView.buffer < 0 || bufferView.buffer >= static_cast<int>(model.buffers.size()))
        throw Error(at + ".bufferView: buffer " + std::to_string(bufferView.buffer) + " does not exist");
    const auto& data = model.buffers[static_cast<std::size_t>(bufferView.buffer)].data;
    if (bufferView.byteOffset > data.size() || bufferView.byteLength > data.size() - bufferView.byteOffset)
        throw Error(at + ".bufferView: buffer view " + std::to_string(view) +
                    " reaches past the end of its buffer");
    return {data.data() + bufferView.byteOffset, bufferView.byteLength};
}

} // namespace

void decodeDracoPrimitives(tinygltf::Model& model, const std::string& source) {
    std::vector<unsigned char> decoded;
    struct Target {
        int accessor;
        Decoded bytes;
    };
    std::vector<Target> targets;
    for (std::size_t m = 0; m < model.meshes.size(); ++m)
        for (std::size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
            tinygltf::Primitive& primitive = model.meshes[m].primitives[p];
            const auto found = primitive.extensions.find("KHR_draco_mesh_compression");
            if (found == primitive.extensions.end()) continue;
            const std::string at = source + ": meshes[" + std::to_string(m) + "].primitives[" +
                                   std::to_string(p) + "].extensions.KHR_draco_mesh_compression";
            const tinygltf::Value& extension = found->second;
            if (!extension.IsObject() || !extension.Get("bufferView").IsNumber() ||
                !extension.Get("attributes").IsObject())
                throw Error(at + ": expected bufferView and attributes");
            const auto [bytes, length] = viewBytes(model, extension.Get("bufferView").GetNumberAsInt(), at);
            draco::DecoderBuffer buffer;
            buffer.Init(reinterpret_cast<const char*>(bytes), length);
            draco::Decoder decoder;
            auto result = decoder.DecodeMeshFromBuffer(&buffer);
            if (!result.ok())
                throw Error(at + ": Draco cannot decode it: " + result.status().error_msg_string());
            const std::unique_ptr<draco::Mesh> mesh = std::move(result).value();
            const std::size_t points = mesh->num_points();

            const auto place = [&](int accessorIndex, const std::string& what, const auto& write) {
                if (accessorIndex < 0 || accessorIndex >= static_cast<int>(model.accessors.size()))
                    throw Error(at + ": " + what + ": accessor " + std::to_string(accessorIndex) +
                                " does not exist");
                while (decoded.size() % 4 != 0)
                    decoded.push_back(0);
                const std::size_t offset = decoded.size();
                write(model.accessors[static_cast<std::size_t>(accessorIndex)]);
                targets.push_back({accessorIndex, {offset, decoded.size() - offset}});
            };
            for (const std::string& name : extension.Get("attributes").Keys()) {
                const auto gltfAttribute = primitive.attributes.find(name);
                if (gltfAttribute == primitive.attributes.end())
                    throw Error(at + ".attributes." + name + ": the primitive has no " + name + " attribute");
                const auto& id = extension.Get("attributes").Get(name);
                const draco::PointAttribute* attribute =
                    id.IsNumber()
                        ? mesh->GetAttributeByUniqueId(static_cast<std::uint32_t>(id.GetNumberAsInt()))
                        : nullptr;
                if (!attribute)
                    throw Error(at + ".attributes." + name + ": no such attribute in the Draco data");
                place(gltfAttribute->second, name, [&](const tinygltf::Accessor& accessor) {
                    const int components = componentsOfType(accessor.type);
                    if (accessor.count != points || components == 0 ||
                        componentSize(accessor.componentType) == 0)
                        throw Error(at + ".attributes." + name + ": its accessor declares " +
                                    std::to_string(accessor.count) + " elements, the Draco data holds " +
                                    std::to_string(points));
                    appendAttribute(*attribute, points, components, accessor.componentType, decoded);
                });
            }
            if (primitive.indices >= 0)
                place(primitive.indices, "indices", [&](tinygltf::Accessor& accessor) {
                    if (accessor.count != 3 * static_cast<std::size_t>(mesh->num_faces()))
                        throw Error(at + ": its indices accessor declares " + std::to_string(accessor.count) +
                                    " indices, the Draco data holds " + std::to_string(mesh->num_faces()) +
                                    " triangles");
                    for (draco::FaceIndex f(0); f < mesh->num_faces(); ++f)
                        for (int corner = 0; corner < 3; ++corner) {
                            const std::uint32_t index = mesh->face(f)[corner].value();
                            const auto* b = reinterpret_cast<const unsigned char*>(&index);
                            decoded.insert(decoded.end(), b, b + 4);
                        }
                    accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
                });
        }
    if (targets.empty()) return;
    // One more buffer holds every decoded primitive; each accessor reads its own buffer view of it.
    tinygltf::Buffer buffer;
    buffer.data = std::move(decoded);
    model.buffers.push_back(std::move(buffer));
    for (const Target& target : targets) {
        tinygltf::BufferView view;
        view.buffer = static_cast<int>(model.buffers.size()) - 1;
        view.byteOffset = target.bytes.offset;
        view.byteLength = target.bytes.length;
        model.bufferViews.push_back(view);
        tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(target.accessor)];
        accessor.bufferView = static_cast<int>(model.bufferViews.size()) - 1;
        accessor.byteOffset = 0;
    }
}

} // namespace texgraph
