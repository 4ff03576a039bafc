// Writing the document back with light-map coordinates. Splitting vertices at chart borders changes every
// baked primitive's vertex count, so each of its attributes is gathered anew through the baked mesh's
// source vertices; the old accessors stay in the document, unused.
#include "gltf/gltf_accessor.hpp"
#include "gltf/gltf_buffer_writer.hpp"
#include "gltf/gltf_document.hpp"
#include "gltf/gltf_images.hpp"
#include "texgraph/error.hpp"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace texgraph {
namespace {

// Gathers accessor `source` of the original model element by element through `sourceVertex`.
int gather(const tinygltf::Model& original, int source, const std::vector<std::uint32_t>& sourceVertex,
           GltfBufferWriter& writer, const std::string& what, bool withBounds) {
    const AccessorView view = accessorView(original, source, what);
    std::vector<unsigned char> elements(sourceVertex.size() * view.elementSize);
    for (std::size_t i = 0; i < sourceVertex.size(); ++i) {
        if (sourceVertex[i] >= view.count)
            throw Error(what + ": has " + std::to_string(view.count) + " elements, fewer than POSITION");
        std::copy_n(view.element(sourceVertex[i]), view.elementSize, elements.data() + i * view.elementSize);
    }
    const tinygltf::Accessor& accessor = original.accessors[static_cast<std::size_t>(source)];
    return writer.add(elements.data(), sourceVertex.size(), view.elementSize, accessor.componentType,
                      accessor.type, accessor.normalized, TINYGLTF_TARGET_ARRAY_BUFFER,
                      withBounds || !accessor.minValues.empty());
}

int indexAccessor(const lightmap::BakedMesh& baked, bool mirrored, GltfBufferWriter& writer) {
    std::vector<std::uint32_t> indices = baked.geometry.indices;
    if (mirrored) // sceneMeshes turned these triangles around for world space; the file keeps its winding
        for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
            std::swap(indices[t + 1], indices[t + 2]);
    if (baked.geometry.vertices.size() <= 65535) {
        std::vector<std::uint16_t> narrow(indices.begin(), indices.end());
        return writer.add(reinterpret_cast<const unsigned char*>(narrow.data()), narrow.size(), 2,
                          TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, false,
                          TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false);
    }
    return writer.add(reinterpret_cast<const unsigned char*>(indices.data()), indices.size(), 4,
                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, false,
                      TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false);
}

void setLightmapExtras(tinygltf::Primitive& primitive, const std::string& image) {
    if (primitive.extras.Type() != tinygltf::NULL_TYPE && !primitive.extras.IsObject()) return;
    tinygltf::Value::Object extras;
    if (primitive.extras.IsObject()) extras = primitive.extras.Get<tinygltf::Value::Object>();
    extras["lightmap"] = tinygltf::Value(
        tinygltf::Value::Object{{"image", tinygltf::Value(image)}, {"texCoord", tinygltf::Value(1)}});
    primitive.extras = tinygltf::Value(std::move(extras));
}

// The texture of atlas `atlas`'s PNG (made on first use: an image, a clamped bilinear sampler without mips,
// since a light map's charts sit side by side), and a copy of `material` (-1: glTF's default) that names it
// in MOZ_lightmap, one per (material, atlas).
int lightmappedMaterial(tinygltf::Model& model, int material, int atlas,
                        std::span<const LightmapFiles> lightmaps, std::map<std::pair<int, int>, int>& made) {
    if (const auto found = made.find({material, atlas}); found != made.end()) return found->second;
    const LightmapFiles& files = lightmaps[static_cast<std::size_t>(atlas)];
    int texture = -1;
    for (std::size_t t = 0; t < model.textures.size(); ++t) {
        const int source = model.textures[t].source;
        if (source >= 0 && model.images[static_cast<std::size_t>(source)].uri == files.png)
            texture = static_cast<int>(t);
    }
    if (texture < 0) {
        tinygltf::Image image;
        image.uri = files.png;
        image.mimeType = "image/png";
        model.images.push_back(image);
        tinygltf::Sampler sampler;
        sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
        sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
        sampler.wrapS = sampler.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
        model.samplers.push_back(sampler);
        tinygltf::Texture entry;
        entry.source = static_cast<int>(model.images.size()) - 1;
        entry.sampler = static_cast<int>(model.samplers.size()) - 1;
        model.textures.push_back(entry);
        texture = static_cast<int>(model.textures.size()) - 1;
    }
    tinygltf::Material copy =
        material >= 0 ? model.materials[static_cast<std::size_t>(material)] : tinygltf::Material{};
    copy.name += (copy.name.empty() ? "" : " ") + std::string("(light map ") + std::to_string(atlas) + ")";
    copy.extensions["MOZ_lightmap"] = tinygltf::Value(
        tinygltf::Value::Object{{"index", tinygltf::Value(texture)},
                                {"texCoord", tinygltf::Value(1)},
                                {"intensity", tinygltf::Value(static_cast<double>(files.intensity))}});
    model.materials.push_back(copy);
    if (std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), "MOZ_lightmap") ==
        model.extensionsUsed.end())
        model.extensionsUsed.push_back("MOZ_lightmap");
    return made[{material, atlas}] = static_cast<int>(model.materials.size()) - 1;
}

// All buffers become one: each keeps its bytes at a 16-byte aligned offset, so every accessor keeps its
// alignment, and buffer views move by their buffer's offset.
std::vector<unsigned char> mergeBuffers(tinygltf::Model& model, const std::string& source) {
    std::vector<unsigned char> merged;
    std::vector<std::size_t> base;
    for (const auto& buffer : model.buffers) {
        merged.resize((merged.size() + 15) / 16 * 16, 0);
        base.push_back(merged.size());
        merged.insert(merged.end(), buffer.data.begin(), buffer.data.end());
    }
    for (std::size_t v = 0; v < model.bufferViews.size(); ++v) {
        auto& view = model.bufferViews[v];
        if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= base.size())
            throw Error(source + ": buffer view " + std::to_string(v) + ": buffer " +
                        std::to_string(view.buffer) + " does not exist");
        view.byteOffset += base[static_cast<std::size_t>(view.buffer)];
        view.buffer = 0;
    }
    return merged;
}

bool safeRelative(const std::filesystem::path& path) {
    if (path.empty() || path.is_absolute() || path.has_root_name()) return false;
    for (const auto& part : path)
        if (part == "..") return false;
    return true;
}

// External images are copied next to the output under the same relative path; one that would land
// outside the output folder is copied into it under its file name.
void planImageCopies(tinygltf::Model& model, const std::filesystem::path& document, GltfFiles& files) {
    for (auto& image : model.images) {
        if (image.uri.empty() || image.uri.rfind("data:", 0) == 0) continue;
        const std::filesystem::path relative = percentDecoded(image.uri);
        const std::filesystem::path source = document.parent_path() / relative;
        std::error_code ec;
        if (!std::filesystem::is_regular_file(source, ec)) continue; // missing: the URI is kept as it was
        if (safeRelative(relative.lexically_normal())) {
            files.copies.emplace_back(relative.lexically_normal(), source);
        } else {
            image.uri = relative.filename().string();
            files.copies.emplace_back(relative.filename(), source);
        }
    }
}

} // namespace

GltfFiles GltfDocument::withLightmapUvs(std::span<const lightmap::BakedMesh> baked,
                                        std::span<const LightmapFiles> lightmaps,
                                        const std::string& stem) const {
    const Impl& impl = *impl_;
    if (baked.size() != impl.instances.size())
        throw Error(impl.name + ": " + std::to_string(baked.size()) + " baked meshes for " +
                    std::to_string(impl.instances.size()) + " primitives");
    GltfFiles files;
    files.gltfName = stem + ".gltf";
    tinygltf::Model out = impl.model;
    std::vector<unsigned char> bin = mergeBuffers(out, impl.name);
    std::map<std::pair<int, int>, int> lightmapped; // (material, atlas) -> its copy with MOZ_lightmap
    GltfBufferWriter writer(out, bin, 0);

    // A mesh drawn by several nodes gets a copy per node after the first: each instance has its own light.
    std::map<int, int> firstNode, meshOfNode;
    for (const GltfInstance& instance : impl.instances) {
        const auto [first, inserted] = firstNode.try_emplace(instance.mesh, instance.node);
        if (first->second == instance.node || meshOfNode.count(instance.node)) continue;
        tinygltf::Mesh copy = impl.model.meshes[static_cast<std::size_t>(instance.mesh)];
        copy.name += (copy.name.empty() ? "" : " ") + std::string("(lightmap node ") +
                     std::to_string(instance.node) + ")";
        out.meshes.push_back(copy);
        meshOfNode[instance.node] = static_cast<int>(out.meshes.size()) - 1;
        out.nodes[static_cast<std::size_t>(instance.node)].mesh = meshOfNode[instance.node];
    }

    for (std::size_t i = 0; i < impl.instances.size(); ++i) {
        const GltfInstance& instance = impl.instances[i];
        const lightmap::BakedMesh& mesh = baked[i];
        const std::string what = impl.primitiveName(instance);
        const int target = meshOfNode.count(instance.node) ? meshOfNode[instance.node] : instance.mesh;
        tinygltf::Primitive& primitive = out.meshes[static_cast<std::size_t>(target)]
                                             .primitives[static_cast<std::size_t>(instance.primitive)];
        const tinygltf::Primitive& source = impl.model.meshes[static_cast<std::size_t>(instance.mesh)]
                                                .primitives[static_cast<std::size_t>(instance.primitive)];
        primitive.attributes.clear();
        for (const auto& [name, accessor] : source.attributes)
            if (name != "TEXCOORD_1") // the light-map set replaces any second set
                primitive.attributes[name] = gather(impl.model, accessor, mesh.sourceVertex, writer,
                                                    what + " " + name, name == "POSITION");
        std::vector<float> uv1;
        for (const Vertex& vertex : mesh.geometry.vertices)
            uv1.insert(uv1.end(), {vertex.uv1.x, vertex.uv1.y});
        primitive.attributes["TEXCOORD_1"] = writer.add(
            reinterpret_cast<const unsigned char*>(uv1.data()), mesh.geometry.vertices.size(), 8,
            TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, false, TINYGLTF_TARGET_ARRAY_BUFFER, true);
        for (std::size_t t = 0; t < source.targets.size(); ++t)
            for (const auto& [name, accessor] : source.targets[t])
                primitive.targets[t][name] =
                    gather(impl.model, accessor, mesh.sourceVertex, writer,
                           what + " morph target " + std::to_string(t) + " " + name, false);
        primitive.indices = indexAccessor(mesh, instance.mirrored, writer);
        if (mesh.atlas >= 0 && static_cast<std::size_t>(mesh.atlas) < lightmaps.size()) {
            setLightmapExtras(primitive, lightmaps[static_cast<std::size_t>(mesh.atlas)].exr);
            primitive.material =
                lightmappedMaterial(out, primitive.material, mesh.atlas, lightmaps, lightmapped);
        }
    }

    planImageCopies(out, impl.path, files);
    // The merged buffer's bytes go to the .bin; TinyGLTF's stream writer would embed them as base64, so it
    // serializes an empty buffer whose entry is replaced below.
    out.buffers.clear();
    if (!bin.empty()) {
        out.buffers.emplace_back();
        files.binName = stem + ".bin";
    }
    tinygltf::TinyGLTF serializer;
    GltfImageWriter imageWriter{.model = &out, .encoded = &impl.encodedImages};
    serializer.SetImageWriter(&writeGltfImage, &imageWriter);
    std::ostringstream stream;
    if (!serializer.WriteGltfSceneToStream(&out, stream, false, false))
        throw Error(impl.name + ": cannot serialize the glTF document");
    nlohmann::ordered_json json = nlohmann::ordered_json::parse(stream.str());
    if (!bin.empty())
        json["buffers"] =
            nlohmann::ordered_json::array({{{"byteLength", bin.size()}, {"uri", files.binName}}});
    files.gltfText = json.dump(2) + "\n";
    files.bin.resize(bin.size());
    std::transform(bin.begin(), bin.end(), files.bin.begin(), [](unsigned char b) { return std::byte{b}; });
    return files;
}

} // namespace texgraph
