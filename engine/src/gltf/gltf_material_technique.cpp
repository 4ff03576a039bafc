#include "gltf/material_lowering.hpp"
#include "texgraph/error.hpp"
#include "texgraph/material_technique.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

namespace texgraph {

constexpr std::string_view kSuppliedImagePrefix = "image ";

constexpr std::string_view kSuppliedChannelInfix = " channel ";

std::string suppliedImageName(const SuppliedImage& image) {
    std::string name = std::string(kSuppliedImagePrefix) + std::to_string(image.image);
    if (image.channel >= 0) name += std::string(kSuppliedChannelInfix) + std::to_string(image.channel);
    return name;
}

SuppliedImage suppliedImageOf(const std::string& name) {
    const auto refuse = [&] { return Error("\"" + name + "\" is not the name of a scene's supplied image"); };
    const auto number = [&](std::string_view digits) {
        if (digits.empty() || digits.find_first_not_of("0123456789") != std::string_view::npos ||
            digits.size() > 9)
            throw refuse();
        return std::stoi(std::string(digits));
    };
    if (!name.starts_with(kSuppliedImagePrefix)) throw refuse();
    const std::string_view rest = std::string_view(name).substr(kSuppliedImagePrefix.size());
    const auto infix = rest.find(kSuppliedChannelInfix);
    if (infix == std::string_view::npos) return {.image = number(rest)};
    const SuppliedImage image{.image = number(rest.substr(0, infix)),
                              .channel = number(rest.substr(infix + kSuppliedChannelInfix.size()))};
    if (image.channel > 3) throw refuse();
    return image;
}

glm::mat3 environmentFromGltfWorld() {
    // Columns: where x, y and z go.
    return glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, 0, 1), glm::vec3(0, -1, 0));
}

glm::mat3 environmentFromWorld(float yawDegrees) {
    if (yawDegrees == 0.0f) return environmentFromGltfWorld(); // bit for bit what an unturned map had
    const float a = glm::radians(-yawDegrees);
    // Columns of the rotation about +y by a: x goes to (cos a, 0, -sin a), z to (sin a, 0, cos a).
    const glm::mat3 turn(glm::vec3(std::cos(a), 0, -std::sin(a)), glm::vec3(0, 1, 0),
                         glm::vec3(std::sin(a), 0, std::cos(a)));
    return environmentFromGltfWorld() * turn;
}

namespace material_lowering {

// The glTF BRDF under the image lighting (or the light map), occlusion, emission.
void lowerMetallicRoughness(Lowering& l) {
    if (l.lightmapped && l.options.prelit) {
        addPrelit(l);
        addOcclusion(l);
        addEmission(l);
        return;
    }
    addBaseColor(l, l.key.unlit);
    if (l.key.unlit) return;
    if (l.lightmapped) {
        addLightmap(l);
    } else {
        // The scene's KHR_lights_punctual lights join the image lighting (only where the scene has some).
        l.t.lightModel.punctualLights = l.options.punctualLights && !l.scene.lights.empty();
        addLitSurface(l);
    }
    addOcclusion(l);
    addEmission(l);
    addNormalTexture(l);
    if (!l.lightmapped) addClearcoatLayer(l);
}

} // namespace material_lowering

// The lowering's pieces (gltf/material_lowering.hpp), in this file only.
using namespace material_lowering;

namespace {

MaterialTechnique lowerMaterial(const ViewScene& scene, const ViewAnalysis& analysis, int primitiveIndex,
                                const MaterialTechniqueOptions& options) {
    const ViewPrimitive& primitive = scene.primitives.at(static_cast<std::size_t>(primitiveIndex));
    const ViewVariantKey& key = analysis.keyOf(static_cast<std::size_t>(primitiveIndex));
    Lowering l{.scene = scene,
               .material = scene.materialOf(primitive),
               .key = key,
               .options = options,
               .primitive = primitiveIndex};
    l.lightmapped =
        options.lightmaps && analysis.lightmapped[static_cast<std::size_t>(primitiveIndex)] && !key.unlit;
    l.t.name = materialName(scene, primitive);
    const bool debug = options.look.debug != ViewDebug::None;
    if (debug) {
        l.t.name += " (" + std::string(viewDebugName(options.look.debug)) + ")";
        lowerDebugView(l);
    } else if (options.look.shading == ViewShading::Classic) {
        l.t.name += " (classic)";
        lowerClassic(l);
    } else {
        lowerMetallicRoughness(l);
    }
    // A technique has at least one stage: where nothing modifies the primary colour, it is passed on.
    if (l.t.stages.empty())
        l.t.stages.push_back(constantStage(combined(rgb(CombineFunction::Replace, kPrevious), kKeepAlpha)));
    if (key.alphaMode == AlphaMode::Mask)
        l.t.alphaTest = {
            .function = CompareFunction::GreaterOrEqual, .reference = l.material.alphaCutoff, .exact = true};
    if (key.alphaMode == AlphaMode::Blend && !debug) {
        l.t.blending = {
            .enable = true, .source = BlendFactor::SrcAlpha, .destination = BlendFactor::OneMinusSrcAlpha};
        l.t.depth.write = false;
    }
    l.t.cull = key.doubleSided ? CullMode::None : CullMode::Back;
    l.t.lightModel.twoSide = key.doubleSided;
    return std::move(l.result);
}

} // namespace

MaterialTechnique materialTechnique(const ViewScene& scene, const ViewAnalysis& analysis, int primitiveIndex,
                                    const MaterialTechniqueOptions& options) {
    MaterialTechnique result = lowerMaterial(scene, analysis, primitiveIndex, options);
    const int material = scene.primitives.at(static_cast<std::size_t>(primitiveIndex)).material;
    for (const MaterialOverride& override : options.overrides) {
        if (override.material != material || material < 0 || options.look.debug != ViewDebug::None) continue;
        Technique& t = result.technique;
        if (override.replace) {
            const std::string name = t.name;
            t = override.technique;
            t.name = name + " (" + override.file + ")";
            result.notes.push_back("technique replaced by " + override.file);
        } else {
            t.stages.insert(t.stages.end(), override.technique.stages.begin(),
                            override.technique.stages.end());
            t.passes.insert(t.passes.end(), override.technique.passes.begin(),
                            override.technique.passes.end());
            result.notes.push_back("extended by the stages and passes of " + override.file);
        }
        result.baseDir = override.baseDir;
    }
    result.technique.valueRange = options.look.values;
    return result;
}

TextureSource prelitSource(const ViewScene& scene, int primitive) {
    const MaterialTexture& lightmap =
        scene.materialOf(scene.primitives.at(static_cast<std::size_t>(primitive))).lightmap;
    return {.kind = TextureSource::Kind::Supplied,
            .path = "prelit " + std::to_string(primitive),
            .colorSpace = ColorSpace::Linear,
            .mipmaps = scene.textures.at(static_cast<std::size_t>(lightmap.texture)).sampler.mipMode !=
                       MipMode::None};
}

std::optional<Technique> prelightChain(const ViewScene& scene, const ViewAnalysis& analysis,
                                       int primitiveIndex) {
    const ViewVariantKey& key = analysis.keyOf(static_cast<std::size_t>(primitiveIndex));
    if (!analysis.lightmapped[static_cast<std::size_t>(primitiveIndex)] || key.unlit) return std::nullopt;
    const ViewPrimitive& primitive = scene.primitives.at(static_cast<std::size_t>(primitiveIndex));
    const MaterialTechniqueOptions options;
    Lowering l{.scene = scene, .material = scene.materialOf(primitive), .key = key, .options = options};
    l.t.name = materialName(scene, primitive) + " (pre-lighting)";
    addBaseColor(l, false);
    addLightmap(l);
    l.t.stages.push_back(
        constantStage(combined(rgb(CombineFunction::Replace, kPrevious),
                               alpha(CombineFunction::Replace, kConstant), glm::vec4(1.0f))));
    return std::move(l.t);
}

MeshData materialTechniqueMesh(const ViewScene& scene, const ViewAnalysis& analysis, int primitiveIndex) {
    const ViewPrimitive& primitive = scene.primitives.at(static_cast<std::size_t>(primitiveIndex));
    const ViewVariantKey& key = analysis.keyOf(static_cast<std::size_t>(primitiveIndex));
    MeshData mesh = primitive.mesh;
    const glm::vec4 factor = scene.materialOf(primitive).baseColorFactor;
    for (Vertex& vertex : mesh.vertices) {
        if (key.vertexColor) vertex.color *= factor;
        const glm::vec3 tangent(vertex.tangent);
        vertex.dPdu = tangent;
        vertex.dPdv = -vertex.tangent.w * glm::cross(vertex.normal, tangent);
    }
    return mesh;
}

} // namespace texgraph
