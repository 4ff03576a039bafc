// The primitives of a glTF scene as the viewer draws them: attributes read with every range checked, flat
// normals where the file has none (as the specification asks), triangle strips and fans unrolled.
#include "gltf/gltf_accessor.hpp"
#include "gltf/gltf_view_parts.hpp"
#include "texgraph/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

namespace texgraph {
namespace {

int attribute(const tinygltf::Primitive& primitive, const std::string& name) {
    const auto found = primitive.attributes.find(name);
    return found == primitive.attributes.end() ? -1 : found->second;
}

// Triangle-list indices from a list, strip or fan (glTF 2.0 section 3.7.2.1 gives the strip and fan orders).
std::vector<std::uint32_t> triangleList(std::vector<std::uint32_t> indices, int mode,
                                        const std::string& what) {
    std::vector<std::uint32_t> list;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (indices.size() % 3 != 0)
            throw Error(what + ": " + std::to_string(indices.size()) +
                        " indices do not make whole triangles");
        return indices;
    }
    for (std::size_t i = 2; i < indices.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            const bool even = i % 2 == 0;
            list.insert(list.end(), {indices[i - 2], indices[even ? i - 1 : i], indices[even ? i : i - 1]});
        } else { // fan
            list.insert(list.end(), {indices[i - 1], indices[i], indices[0]});
        }
    }
    return list;
}

// Every triangle given vertices of its own with the face's normal (zero for a triangle without area: the
// shader then takes the normal from the rasterized position's derivatives). `source` follows: the file's
// vertex each new one was copied from.
void makeFlatNormals(MeshData& mesh, std::vector<std::uint32_t>* source) {
    if (source) {
        std::vector<std::uint32_t> flatSource;
        for (const std::uint32_t index : mesh.indices)
            flatSource.push_back((*source)[index]);
        *source = std::move(flatSource);
    }
    MeshData flat;
    flat.vertices.reserve(mesh.indices.size());
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[t]];
        const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        const glm::dvec3 n =
            glm::cross(glm::dvec3(b.position - a.position), glm::dvec3(c.position - a.position));
        const double length = glm::length(n);
        const glm::vec3 normal = length > 0.0 ? glm::vec3(n / length) : glm::vec3(0.0f);
        for (const Vertex* v : {&a, &b, &c}) {
            Vertex copy = *v;
            copy.normal = normal;
            flat.vertices.push_back(copy);
        }
    }
    flat.indices.resize(flat.vertices.size());
    std::iota(flat.indices.begin(), flat.indices.end(), 0u);
    mesh = std::move(flat);
}

bool quantized(const tinygltf::Model& model, int accessor) {
    return model.accessors[static_cast<std::size_t>(accessor)].componentType != TINYGLTF_COMPONENT_TYPE_FLOAT;
}

glm::vec3 unitOr(const glm::vec3& v, const glm::vec3& fallback) {
    const float length = glm::length(v);
    return length > 0.0f ? v / length : fallback;
}

// JOINTS_n / WEIGHTS_n pairs and morph targets, where a skin or targets use them.
std::shared_ptr<PrimitiveDeformation> readDeformation(const tinygltf::Model& model,
                                                      const GltfInstance& instance,
                                                      const tinygltf::Primitive& primitive,
                                                      std::size_t vertexCount, const std::string& what,
                                                      const std::string& path) {
    auto deformation = std::make_shared<PrimitiveDeformation>();
    const int skin = instance.node >= 0 ? model.nodes[static_cast<std::size_t>(instance.node)].skin : -1;
    if (skin >= static_cast<int>(model.skins.size()))
        throw Error(what + ": nodes[" + std::to_string(instance.node) + "].skin: skin " +
                    std::to_string(skin) + " does not exist");
    if (skin >= 0 && attribute(primitive, "JOINTS_0") >= 0) {
        deformation->skin = skin;
        const std::size_t joints = model.skins[static_cast<std::size_t>(skin)].joints.size();
        // Every JOINTS_n / WEIGHTS_n pair, read and checked once.
        std::vector<std::vector<glm::u16vec4>> jointSets;
        std::vector<std::vector<glm::vec4>> weightSets;
        for (int set = 0; attribute(primitive, "JOINTS_" + std::to_string(set)) >= 0; ++set) {
            const std::string name = std::to_string(set);
            const int weightsAccessor = attribute(primitive, "WEIGHTS_" + name);
            if (weightsAccessor < 0)
                throw Error(what + ": " + path + ".attributes: JOINTS_" + name + " has no WEIGHTS_" + name);
            jointSets.push_back(
                readJoints(model, attribute(primitive, "JOINTS_" + name), what + " JOINTS_" + name));
            weightSets.push_back(
                readVec4(model, weightsAccessor, AccessorUse::JointWeights, what + " WEIGHTS_" + name));
            if (jointSets.back().size() != vertexCount || weightSets.back().size() != vertexCount)
                throw Error(what + " JOINTS_" + name + ", WEIGHTS_" + name + ": " +
                            std::to_string(jointSets.back().size()) + " and " +
                            std::to_string(weightSets.back().size()) + " elements, but POSITION has " +
                            std::to_string(vertexCount));
        }
        const std::size_t sets = jointSets.size();
        deformation->influencesPerVertex = static_cast<int>(4 * sets);
        deformation->joints.resize(vertexCount * sets * 4);
        deformation->weights.resize(vertexCount * sets * 4);
        for (std::size_t set = 0; set < sets; ++set) {
            const std::string name = std::to_string(set);
            const auto& j = jointSets[set];
            const auto& w = weightSets[set];
            for (std::size_t v = 0; v < vertexCount; ++v)
                for (int c = 0; c < 4; ++c) {
                    const std::size_t at = (v * sets + set) * 4 + static_cast<std::size_t>(c);
                    if (w[v][c] != 0.0f && j[v][c] >= joints)
                        throw Error(what + " JOINTS_" + name + ": element " + std::to_string(v) +
                                    " names joint " + std::to_string(j[v][c]) + ", but the skin has " +
                                    std::to_string(joints));
                    deformation->joints[at] = w[v][c] != 0.0f ? j[v][c] : 0;
                    deformation->weights[at] = w[v][c];
                }
        }
    }
    for (std::size_t t = 0; t < primitive.targets.size(); ++t) {
        MorphTarget target;
        const std::string name = what + " targets[" + std::to_string(t) + "] ";
        const auto read = [&](const char* attributeName, AccessorUse use, std::vector<glm::vec3>& into) {
            const auto found = primitive.targets[t].find(attributeName);
            if (found == primitive.targets[t].end()) return;
            into = readVec3(model, found->second, use, name + attributeName);
            if (into.size() != vertexCount)
                throw Error(name + attributeName + ": " + std::to_string(into.size()) +
                            " elements, but POSITION has " + std::to_string(vertexCount));
        };
        read("POSITION", AccessorUse::MorphPosition, target.position);
        read("NORMAL", AccessorUse::MorphDirection, target.normal);
        read("TANGENT", AccessorUse::MorphDirection, target.tangent);
        deformation->targets.push_back(std::move(target));
    }
    if (deformation->skin < 0 && deformation->targets.empty()) return nullptr;
    deformation->source.resize(vertexCount);
    std::iota(deformation->source.begin(), deformation->source.end(), 0u);
    return deformation;
}

ViewPrimitive readPrimitive(const GltfDocument::Impl& document, const GltfInstance& instance) {
    const tinygltf::Model& model = document.model;
    const tinygltf::Primitive& primitive = model.meshes[static_cast<std::size_t>(instance.mesh)]
                                               .primitives[static_cast<std::size_t>(instance.primitive)];
    ViewPrimitive result;
    result.name = document.primitiveName(instance);
    const std::string& what = result.name;
    const std::string path = "meshes[" + std::to_string(instance.mesh) + "].primitives[" +
                             std::to_string(instance.primitive) + "]";
    if (primitive.material >= static_cast<int>(model.materials.size()))
        throw Error(what + ": " + path + ".material: material " + std::to_string(primitive.material) +
                    " does not exist");
    result.material = result.fileMaterial = primitive.material;
    if (const auto found = primitive.extensions.find("KHR_materials_variants");
        found != primitive.extensions.end() && found->second.Has("mappings")) {
        // An index, or -1 for anything else (a non-number, a fraction, out of int's range).
        const auto index = [](const tinygltf::Value& value) {
            if (!value.IsNumber()) return -1;
            const double number = value.GetNumberAsDouble();
            return number >= 0 && number < 1e9 && number == std::floor(number) ? static_cast<int>(number)
                                                                               : -1;
        };
        const auto& mappings = found->second.Get("mappings");
        const std::string mappingsPath = path + ".extensions.KHR_materials_variants.mappings";
        const auto& root = model.extensions.find("KHR_materials_variants");
        const std::size_t variants = root != model.extensions.end() && root->second.Has("variants")
                                         ? root->second.Get("variants").ArrayLen()
                                         : 0;
        result.variantMaterials.assign(variants, primitive.material);
        for (std::size_t m = 0; m < mappings.ArrayLen(); ++m) {
            const auto& mapping = mappings.Get(static_cast<int>(m));
            const std::string at = mappingsPath + "[" + std::to_string(m) + "]";
            if (!mapping.IsObject() || !mapping.Get("variants").IsArray())
                throw Error(what + ": " + at + ": expected an object with material and a variants array");
            const int material = index(mapping.Get("material"));
            if (material < 0 || material >= static_cast<int>(model.materials.size()))
                throw Error(what + ": " + at + ".material: material " + std::to_string(material) +
                            " does not exist");
            const auto& list = mapping.Get("variants");
            for (std::size_t v = 0; v < list.ArrayLen(); ++v) {
                const int variant = index(list.Get(static_cast<int>(v)));
                if (variant < 0 || variant >= static_cast<int>(variants))
                    throw Error(what + ": " + at + ".variants[" + std::to_string(v) + "]: variant " +
                                std::to_string(variant) + " does not exist (the file names " +
                                std::to_string(variants) + ")");
                result.variantMaterials[static_cast<std::size_t>(variant)] = material;
            }
        }
    }
    const int positionAccessor = attribute(primitive, "POSITION");
    if (positionAccessor < 0) throw Error(what + ": " + path + ".attributes: has no POSITION");
    const auto positions = readVec3(model, positionAccessor, AccessorUse::Position, what + " POSITION");
    auto sameCount = [&](std::size_t count, const std::string& name) {
        if (count != positions.size())
            throw Error(what + " " + name + ": " + std::to_string(count) + " elements, but POSITION has " +
                        std::to_string(positions.size()));
    };
    MeshData& mesh = result.mesh;
    mesh.vertices.resize(positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v)
        mesh.vertices[v].position = positions[v];
    if (const int a = attribute(primitive, "NORMAL"); a >= 0) {
        const auto normals = readVec3(model, a, AccessorUse::Normal, what + " NORMAL");
        sameCount(normals.size(), "NORMAL");
        // Quantized normals are unit length only to within their steps.
        const bool renormalize = quantized(model, a);
        for (std::size_t v = 0; v < normals.size(); ++v)
            mesh.vertices[v].normal = renormalize ? unitOr(normals[v], glm::vec3(0, 0, 1)) : normals[v];
        result.hasNormals = true;
    }
    if (const int a = attribute(primitive, "TANGENT"); a >= 0) {
        const auto tangents = readVec4(model, a, AccessorUse::Tangent, what + " TANGENT");
        sameCount(tangents.size(), "TANGENT");
        const bool renormalize = quantized(model, a);
        for (std::size_t v = 0; v < tangents.size(); ++v) {
            const glm::vec3 xyz(tangents[v]);
            mesh.vertices[v].tangent = glm::vec4(renormalize ? unitOr(xyz, glm::vec3(1, 0, 0)) : xyz,
                                                 tangents[v].w < 0.0f ? -1.0f : 1.0f);
        }
        result.hasTangents = true;
    }
    for (int set = 0;; ++set) {
        const int a = attribute(primitive, "TEXCOORD_" + std::to_string(set));
        if (a < 0) break;
        result.texCoordSets = set + 1;
        if (set > 1)
            continue; // the engine's vertex holds two sets; the analysis reports a material that reads more
        const auto uv = readTexCoords(model, a, what + " TEXCOORD_" + std::to_string(set));
        sameCount(uv.size(), "TEXCOORD_" + std::to_string(set));
        for (std::size_t v = 0; v < uv.size(); ++v)
            (set == 0 ? mesh.vertices[v].uv0 : mesh.vertices[v].uv1) = uv[v];
    }
    if (const int a = attribute(primitive, "COLOR_0"); a >= 0) {
        const auto colors = readColors(model, a, what + " COLOR_0");
        sameCount(colors.size(), "COLOR_0");
        for (std::size_t v = 0; v < colors.size(); ++v)
            mesh.vertices[v].color = colors[v];
        result.hasColors = true;
    }
    std::vector<std::uint32_t> indices;
    if (primitive.indices >= 0) {
        indices = readIndices(model, primitive.indices, positions.size(), what + " indices");
    } else {
        indices.resize(positions.size());
        std::iota(indices.begin(), indices.end(), 0u);
    }
    mesh.indices = triangleList(std::move(indices), primitive.mode, what);
    result.node = instance.node;
    auto deformation = readDeformation(model, instance, primitive, positions.size(), what, path);
    if (instance
            .mirrored) // a mirroring node turns counter-clockwise triangles clockwise: keep them front-facing
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
            std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
    if (!result.hasNormals) makeFlatNormals(mesh, deformation ? &deformation->source : nullptr);
    result.deformation = std::move(deformation);

    result.world = glm::mat4(instance.world);
    result.boundsMin = glm::vec3(std::numeric_limits<float>::max());
    result.boundsMax = glm::vec3(std::numeric_limits<float>::lowest());
    for (const std::uint32_t index : mesh.indices) {
        const glm::vec3 p(instance.world * glm::dvec4(mesh.vertices[index].position, 1.0));
        result.boundsMin = glm::min(result.boundsMin, p);
        result.boundsMax = glm::max(result.boundsMax, p);
    }
    return result;
}

const char* modeName(int mode) {
    static const char* const names[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP"};
    return mode >= 0 && mode <= 3 ? names[mode] : "unknown";
}

} // namespace

std::vector<ViewPrimitive> viewPrimitives(const GltfDocument::Impl& document,
                                          std::vector<std::string>& warnings) {
    std::vector<ViewPrimitive> primitives;
    for (const GltfInstance& instance : document.instances) {
        const auto& primitive = document.model.meshes[static_cast<std::size_t>(instance.mesh)]
                                    .primitives[static_cast<std::size_t>(instance.primitive)];
        const int mode = primitive.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            warnings.push_back(document.primitiveName(instance) + ": mode " + std::to_string(mode) + " (" +
                               modeName(mode) + ") is not drawn: the viewer draws triangles only");
            continue;
        }
        ViewPrimitive read = readPrimitive(document, instance);
        if (!read.mesh.indices.empty()) primitives.push_back(std::move(read));
    }
    return primitives;
}

void ensureTangents(ViewPrimitive& primitive) {
    if (primitive.hasTangents || primitive.tangentsGenerated) return;
    computeSurfaceDerivatives(primitive.mesh, false);
    // The engine's handedness follows dP/dv; glTF's v runs down the image while a normal map's +y points up
    // it, so glTF's bitangent is -dP/dv (what MikkTSpace gives for glTF's coordinates).
    for (Vertex& vertex : primitive.mesh.vertices)
        vertex.tangent.w = -vertex.tangent.w;
    primitive.tangentsGenerated = true;
}

} // namespace texgraph
