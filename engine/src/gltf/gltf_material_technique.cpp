#include "texgraph/error.hpp"
#include "texgraph/material_technique.hpp"

#include <algorithm>
#include <string_view>

namespace texgraph {
namespace {

constexpr CombineSource kTexture{SourceKind::Texture};
constexpr CombineSource kPrevious{SourceKind::Previous};
constexpr CombineSource kConstant{SourceKind::Constant};

CombineChannel rgb(CombineFunction function, CombineSource a0, CombineSource a1 = kPrevious,
                   CombineSource a2 = kConstant) {
    return {.function = function,
            .sources = {a0, a1, a2},
            .operands = {Operand::SrcColor, Operand::SrcColor, Operand::SrcColor}};
}

CombineChannel alpha(CombineFunction function, CombineSource a0, CombineSource a1 = kPrevious,
                     CombineSource a2 = kConstant) {
    return {.function = function,
            .sources = {a0, a1, a2},
            .operands = {Operand::SrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha}};
}

const CombineChannel kKeepAlpha = alpha(CombineFunction::Replace, kPrevious);

Stage combined(CombineChannel rgbChannel, CombineChannel alphaChannel, glm::vec4 constant = glm::vec4(0.0f)) {
    Stage stage;
    stage.mode = EnvMode::Combine;
    stage.combine = {.rgb = rgbChannel, .alpha = alphaChannel};
    stage.constant = constant;
    return stage;
}

// For stages whose arguments are a constant and PREVIOUS: every stage has a texture, and one texel of white
// costs nothing to sample (the unused sample is compiled away).
TextureSource whiteTexel() {
    TextureSource white;
    white.kind = TextureSource::Kind::Procedural;
    white.procedural = {.size = 1, .cells = 1, .colorA = glm::vec4(1.0f), .colorB = glm::vec4(1.0f)};
    white.colorSpace = ColorSpace::Linear;
    white.mipmaps = false;
    return white;
}

// KHR_texture_transform's affine 3x3 on (u, v, 1) as the texture matrix on (s, t, r, q).
glm::mat4 textureMatrixOf(const glm::mat3& m) {
    glm::mat4 matrix(1.0f);
    matrix[0][0] = m[0][0];
    matrix[0][1] = m[0][1];
    matrix[1][0] = m[1][0];
    matrix[1][1] = m[1][1];
    matrix[3][0] = m[2][0];
    matrix[3][1] = m[2][1];
    return matrix;
}

TextureSource suppliedSource(const ViewScene& scene, const MaterialTexture& texture, ColorSpace space,
                             BaseFormat format = BaseFormat::Rgba) {
    const ViewTexture& viewTexture = scene.textures[static_cast<std::size_t>(texture.texture)];
    TextureSource source;
    source.kind = TextureSource::Kind::Supplied;
    source.path = suppliedImageName(viewTexture.image);
    source.baseFormat = format;
    source.colorSpace = space;
    source.mipmaps = viewTexture.sampler.mipMode != MipMode::None; // the analysis's rule: level 0 otherwise
    return source;
}

// A stage reading `texture` (in colour space `space`) through its sampler, UV set and transform.
Stage textureStage(const ViewScene& scene, const MaterialTexture& texture, ColorSpace space, Stage stage,
                   BaseFormat format = BaseFormat::Rgba) {
    stage.texture = suppliedSource(scene, texture, space, format);
    stage.sampler = scene.textures[static_cast<std::size_t>(texture.texture)].sampler;
    stage.texCoord.source = texture.texCoord == 1 ? TexCoordSource::Uv1 : TexCoordSource::Uv0;
    stage.textureMatrix = textureMatrixOf(texture.transform);
    return stage;
}

Stage textureStage(const ViewScene& scene, const ViewMaterial& material, MaterialSlot slot, Stage stage,
                   BaseFormat format = BaseFormat::Rgba) {
    return textureStage(scene, material.slot(slot), materialSlotColorSpace(slot), stage, format);
}

Stage constantStage(Stage stage) {
    stage.texture = whiteTexel();
    stage.sampler = SamplerDesc::nearest(Wrap::Repeat);
    return stage;
}

std::string materialName(const ViewScene& scene, const ViewPrimitive& primitive) {
    if (primitive.material < 0) return "default material";
    const ViewMaterial& material = scene.materials[static_cast<std::size_t>(primitive.material)];
    return material.name.empty() ? "material " + std::to_string(primitive.material) : material.name;
}

} // namespace

constexpr std::string_view kSuppliedImagePrefix = "image ";

std::string suppliedImageName(int image) {
    return std::string(kSuppliedImagePrefix) + std::to_string(image);
}

int suppliedImageIndex(const std::string& name) {
    const std::string_view digits =
        std::string_view(name).substr(std::min(name.size(), kSuppliedImagePrefix.size()));
    if (!name.starts_with(kSuppliedImagePrefix) || digits.empty() ||
        digits.find_first_not_of("0123456789") != std::string_view::npos || digits.size() > 9)
        throw Error("\"" + name + "\" is not the name of a scene's supplied image");
    return std::stoi(std::string(digits));
}

glm::mat3 environmentFromGltfWorld() {
    // Columns: where x, y and z go.
    return glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, 0, 1), glm::vec3(0, -1, 0));
}

namespace {

MaterialTechnique lowerMaterial(const ViewScene& scene, const ViewAnalysis& analysis, int primitiveIndex,
                                const MaterialTechniqueOptions& options) {
    const float exposure = options.exposure;
    const ViewPrimitive& primitive = scene.primitives.at(static_cast<std::size_t>(primitiveIndex));
    const ViewMaterial& material = scene.materialOf(primitive);
    const ViewVariantKey& key = analysis.keyOf(static_cast<std::size_t>(primitiveIndex));
    MaterialTechnique result;
    Technique& t = result.technique;
    t.name = materialName(scene, primitive);
    const bool opaque = key.alphaMode == AlphaMode::Opaque;
    const glm::vec4 factor = material.baseColorFactor;

    // The base colour: factor x COLOR_0 as the primary colour (the mesh carries the product), times the
    // texture; unlit colours carry the exposure as well.
    t.primary = key.vertexColor ? PrimaryColor::VertexColor : PrimaryColor::Material;
    t.material.diffuse = glm::vec4(glm::vec3(factor) * (key.unlit ? exposure : 1.0f), factor.a);
    if (key.unlit && key.vertexColor && exposure != 1.0f)
        t.stages.push_back(constantStage(combined(rgb(CombineFunction::Modulate, kConstant, kPrevious),
                                                  kKeepAlpha, glm::vec4(glm::vec3(exposure), 1.0f))));
    const CombineChannel baseAlpha = opaque ? alpha(CombineFunction::Replace, kConstant)
                                            : alpha(CombineFunction::Modulate, kTexture, kPrevious);
    if (key.has(MaterialSlot::BaseColor))
        t.stages.push_back(textureStage(
            scene, material, MaterialSlot::BaseColor,
            combined(rgb(CombineFunction::Modulate, kTexture, kPrevious), baseAlpha, glm::vec4(1.0f))));
    else if (opaque)
        t.stages.push_back(
            constantStage(combined(rgb(CombineFunction::Replace, kPrevious), baseAlpha, glm::vec4(1.0f))));

    const bool lightmapped =
        options.lightmaps && analysis.lightmapped[static_cast<std::size_t>(primitiveIndex)] && !key.unlit;
    if (options.lightmapOnly) { // the debug view: a white surface under the light map, opaque
        t.stages.clear();
        t.passes.clear();
        t.primary = PrimaryColor::Material;
        t.material.diffuse = glm::vec4(1.0f);
        t.stages.push_back(
            constantStage(combined(rgb(CombineFunction::Replace, kPrevious),
                                   alpha(CombineFunction::Replace, kConstant), glm::vec4(1.0f))));
    }
    if (lightmapped) {
        // The radiance a white Lambertian surface sends under irradiance E is E / pi: the texel times
        // intensity / pi, at the exposure. A stage holds at most 1 and scales by 1, 2 or 4 (RGB_SCALE, as
        // light maps were stored at half or quarter intensity), so the rest of the factor is a constant.
        const float radiancePerTexel = material.lightmapIntensity / 3.14159265f * exposure;
        const int scale = radiancePerTexel <= 1.0f ? 1 : radiancePerTexel <= 2.0f ? 2 : 4;
        const float rest = radiancePerTexel / static_cast<float>(scale);
        if (rest > 1.0f)
            result.notes.push_back(
                "the light map's intensity / pi x exposure is above 4: its light is clamped");
        if (rest != 1.0f)
            t.stages.push_back(
                constantStage(combined(rgb(CombineFunction::Modulate, kConstant, kPrevious), kKeepAlpha,
                                       glm::vec4(glm::vec3(std::min(rest, 1.0f)), 1.0f))));
        Stage light = combined(rgb(CombineFunction::Modulate, kTexture, kPrevious), kKeepAlpha);
        light.combine.rgb.scale = scale;
        t.stages.push_back(textureStage(scene, material.lightmap, ColorSpace::Srgb, light));
        result.notes.push_back("light map (MOZ_lightmap, intensity " +
                               std::to_string(material.lightmapIntensity) +
                               "): base colour x E / pi in place of the environment's light");
    }
    if (options.lightmapOnly) return result;
    if (!key.unlit) {
        if (!lightmapped) {
            const glm::vec4 factors(0.0f, material.roughnessFactor, material.metallicFactor, 1.0f);
            Stage lit = combined(rgb(CombineFunction::MetallicRoughness, kPrevious, kTexture, kConstant),
                                 kKeepAlpha, factors);
            t.stages.push_back(key.has(MaterialSlot::MetallicRoughness)
                                   ? textureStage(scene, material, MaterialSlot::MetallicRoughness, lit)
                                   : constantStage(lit));
        }
        if (key.has(MaterialSlot::Occlusion)) {
            const Stage occlusion = combined(rgb(CombineFunction::Modulate, kTexture, kPrevious), kKeepAlpha);
            if (material.occlusionStrength >= 1.0f) {
                t.stages.push_back(
                    textureStage(scene, material, MaterialSlot::Occlusion, occlusion, BaseFormat::Luminance));
            } else {
                // 1 + s (o - 1) = o s + 1 (1 - s): INTERPOLATE of the texture and white by the strength,
                // with the constant (0, 0, 0, s): white is ONE_MINUS_SRC_COLOR of it, s its alpha.
                const float strength = std::max(material.occlusionStrength, 0.0f);
                CombineChannel interpolate =
                    rgb(CombineFunction::Interpolate, kTexture, kConstant, kConstant);
                interpolate.operands = {Operand::SrcColor, Operand::OneMinusSrcColor, Operand::SrcAlpha};
                ExtraPass pass{.name = "occlusion", .primary = PrimaryColor::Material};
                pass.stages.push_back(
                    textureStage(scene, material, MaterialSlot::Occlusion,
                                 combined(interpolate, alpha(CombineFunction::Replace, kConstant),
                                          glm::vec4(0.0f, 0.0f, 0.0f, strength)),
                                 BaseFormat::Luminance));
                t.passes.push_back(std::move(pass));
                Stage read = occlusion;
                read.texture = {.kind = TextureSource::Kind::Pass, .pass = "occlusion"};
                read.sampler = SamplerDesc::nearest(Wrap::ClampToEdge);
                t.stages.push_back(read);
            }
        }
        const glm::vec3 emissive = material.emissiveFactor * exposure;
        if (glm::any(glm::greaterThan(emissive, glm::vec3(1.0f))))
            result.notes.push_back(
                "emission above 1 (factor x strength x exposure) is clamped to 1, as every "
                "colour a stage holds");
        if (key.has(MaterialSlot::Emissive)) {
            ExtraPass pass{.name = "emissive", .primary = PrimaryColor::Material};
            pass.stages.push_back(
                textureStage(scene, material, MaterialSlot::Emissive,
                             combined(rgb(CombineFunction::Modulate, kTexture, kConstant),
                                      alpha(CombineFunction::Replace, kConstant),
                                      glm::vec4(glm::min(emissive, glm::vec3(1.0f)), 1.0f))));
            t.passes.push_back(std::move(pass));
            Stage add = combined(rgb(CombineFunction::Add, kTexture, kPrevious), kKeepAlpha);
            add.texture = {.kind = TextureSource::Kind::Pass, .pass = "emissive"};
            add.sampler = SamplerDesc::nearest(Wrap::ClampToEdge);
            t.stages.push_back(add);
        } else if (glm::any(glm::greaterThan(emissive, glm::vec3(0.0f)))) {
            t.stages.push_back(
                constantStage(combined(rgb(CombineFunction::Add, kConstant, kPrevious), kKeepAlpha,
                                       glm::vec4(glm::min(emissive, glm::vec3(1.0f)), 1.0f))));
        }
        if (key.has(MaterialSlot::Normal)) {
            const MaterialTexture& normal = material.slot(MaterialSlot::Normal);
            if (normal.texCoord != 0 || normal.transformed) {
                result.notes.push_back(
                    "normalTexture reads TEXCOORD_" + std::to_string(normal.texCoord) +
                    (normal.transformed ? " through KHR_texture_transform" : "") +
                    ": the bump stage reads TEXCOORD_0 untransformed only, so the normal is not bumped");
            } else {
                t.bump.variant = BumpVariant::SuppliedNormalMap;
                t.bump.normalMap = suppliedSource(scene, normal, ColorSpace::Linear);
                t.bump.sampler = scene.textures[static_cast<std::size_t>(normal.texture)].sampler;
                t.bump.scale = material.normalScale;
                t.bump.storage = BumpStorage::Rg16F;
            }
        }
    }
    if (key.alphaMode == AlphaMode::Mask)
        t.alphaTest = {
            .function = CompareFunction::GreaterOrEqual, .reference = material.alphaCutoff, .exact = true};
    if (key.alphaMode == AlphaMode::Blend) {
        t.blending = {
            .enable = true, .source = BlendFactor::SrcAlpha, .destination = BlendFactor::OneMinusSrcAlpha};
        t.depth.write = false;
    }
    t.cull = key.doubleSided ? CullMode::None : CullMode::Back;
    t.lightModel.twoSide = key.doubleSided;
    return result;
}

} // namespace

MaterialTechnique materialTechnique(const ViewScene& scene, const ViewAnalysis& analysis, int primitiveIndex,
                                    const MaterialTechniqueOptions& options) {
    MaterialTechnique result = lowerMaterial(scene, analysis, primitiveIndex, options);
    const int material = scene.primitives.at(static_cast<std::size_t>(primitiveIndex)).material;
    for (const MaterialOverride& override : options.overrides) {
        if (override.material != material || material < 0 || options.lightmapOnly) continue;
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
    return result;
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
