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
    source.path = suppliedImageName({.image = viewTexture.image});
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

namespace {

// What every lowering of one primitive reads.
struct Lowering {
    const ViewScene& scene;
    const ViewMaterial& material;
    const ViewVariantKey& key;
    const MaterialTechniqueOptions& options;
    int primitive = 0;
    bool lightmapped = false;
    MaterialTechnique result;
    Technique& t = result.technique;
};

// A stage reading one channel of the material's texture in `slot` alone, as `format` (LUMINANCE: in the
// colour, INTENSITY: in the alpha as well).
Stage channelStage(const Lowering& l, MaterialSlot slot, int channel, BaseFormat format, Stage stage) {
    stage = textureStage(l.scene, l.material, slot, stage, format);
    stage.texture.path =
        suppliedImageName({.image = suppliedImageOf(stage.texture.path).image, .channel = channel});
    return stage;
}

// A factor as stages can apply it: a stage holds at most 1 and scales by 1, 2 or 4 (RGB_SCALE, as light
// maps were stored at half or quarter intensity), so a factor is a scale times the rest, a constant (clamped
// to 1 above 4 in all).
struct StageFactor {
    int scale = 1;
    float rest = 1.0f;
};

StageFactor stageFactor(float value) {
    const int scale = value <= 1.0f ? 1 : value <= 2.0f ? 2 : 4;
    return {scale, value / static_cast<float>(scale)};
}

Stage multiplyByConstant(float value) {
    return constantStage(combined(rgb(CombineFunction::Modulate, kConstant, kPrevious), kKeepAlpha,
                                  glm::vec4(glm::vec3(std::min(value, 1.0f)), 1.0f)));
}

// PREVIOUS's colour times the exposure, in one stage (an exposure above 4 is clamped to 4).
Stage exposureStage(float exposure) {
    const StageFactor factor = stageFactor(exposure);
    Stage exposed = multiplyByConstant(factor.rest);
    exposed.combine.rgb.scale = factor.scale;
    return exposed;
}

// factor x COLOR_0 as the primary colour (the mesh carries the product), times the base colour texture;
// alpha 1 for OPAQUE. Unlit colours carry the exposure as well.
void addBaseColor(Lowering& l, bool unlit) {
    const float exposure = l.options.exposure;
    const bool opaque = l.key.alphaMode == AlphaMode::Opaque;
    const glm::vec4 factor = l.material.baseColorFactor;
    l.t.primary = l.key.vertexColor ? PrimaryColor::VertexColor : PrimaryColor::Material;
    l.t.material.diffuse = glm::vec4(glm::vec3(factor) * (unlit ? exposure : 1.0f), factor.a);
    if (unlit && l.key.vertexColor && exposure != 1.0f) l.t.stages.push_back(exposureStage(exposure));
    const CombineChannel baseAlpha = opaque ? alpha(CombineFunction::Replace, kConstant)
                                            : alpha(CombineFunction::Modulate, kTexture, kPrevious);
    if (l.key.has(MaterialSlot::BaseColor))
        l.t.stages.push_back(textureStage(
            l.scene, l.material, MaterialSlot::BaseColor,
            combined(rgb(CombineFunction::Modulate, kTexture, kPrevious), baseAlpha, glm::vec4(1.0f))));
    else if (opaque)
        l.t.stages.push_back(
            constantStage(combined(rgb(CombineFunction::Replace, kPrevious), baseAlpha, glm::vec4(1.0f))));
}

// MODULATE by E / pi: the radiance a white Lambertian surface sends under the light map's irradiance E,
// at the exposure.
void addLightmap(Lowering& l) {
    const StageFactor factor = stageFactor(l.material.lightmapIntensity / 3.14159265f * l.options.exposure);
    if (factor.rest > 1.0f)
        l.result.notes.push_back(
            "the light map's intensity / pi x exposure is above 4: its light is clamped");
    if (factor.rest != 1.0f) l.t.stages.push_back(multiplyByConstant(factor.rest));
    Stage light = combined(rgb(CombineFunction::Modulate, kTexture, kPrevious), kKeepAlpha);
    light.combine.rgb.scale = factor.scale;
    l.t.stages.push_back(textureStage(l.scene, l.material.lightmap, ColorSpace::Srgb, light));
    l.result.notes.push_back("light map (MOZ_lightmap, intensity " +
                             std::to_string(l.material.lightmapIntensity) +
                             "): base colour x E / pi in place of the environment's light");
}

// MODULATE by the occlusion texture's red channel: 1 + s (o - 1) for a strength s below 1.
void addOcclusion(Lowering& l) {
    if (!l.key.has(MaterialSlot::Occlusion)) return;
    const Stage occlusion = combined(rgb(CombineFunction::Modulate, kTexture, kPrevious), kKeepAlpha);
    if (l.material.occlusionStrength >= 1.0f) {
        l.t.stages.push_back(
            textureStage(l.scene, l.material, MaterialSlot::Occlusion, occlusion, BaseFormat::Luminance));
        return;
    }
    // 1 + s (o - 1) = o s + 1 (1 - s): INTERPOLATE of the texture and white by the strength, with the
    // constant (0, 0, 0, s): white is ONE_MINUS_SRC_COLOR of it, s its alpha.
    const float strength = std::max(l.material.occlusionStrength, 0.0f);
    CombineChannel interpolate = rgb(CombineFunction::Interpolate, kTexture, kConstant, kConstant);
    interpolate.operands = {Operand::SrcColor, Operand::OneMinusSrcColor, Operand::SrcAlpha};
    ExtraPass pass{.name = "occlusion", .primary = PrimaryColor::Material};
    pass.stages.push_back(textureStage(l.scene, l.material, MaterialSlot::Occlusion,
                                       combined(interpolate, alpha(CombineFunction::Replace, kConstant),
                                                glm::vec4(0.0f, 0.0f, 0.0f, strength)),
                                       BaseFormat::Luminance));
    l.t.passes.push_back(std::move(pass));
    Stage read = occlusion;
    read.texture = {.kind = TextureSource::Kind::Pass, .pass = "occlusion"};
    read.sampler = SamplerDesc::nearest(Wrap::ClampToEdge);
    l.t.stages.push_back(read);
}

// A stage combining an extra pass's result at the same fragment into the chain.
Stage readPass(const std::string& pass, CombineChannel rgbChannel) {
    Stage stage = combined(rgbChannel, kKeepAlpha);
    stage.texture = {.kind = TextureSource::Kind::Pass, .pass = pass};
    stage.sampler = SamplerDesc::nearest(Wrap::ClampToEdge);
    return stage;
}

// The emission: the texture times the factor (an extra pass), or the factor alone, ADDed; `add` false: the
// emission is the colour.
void addEmission(Lowering& l, bool add = true) {
    const glm::vec3 emissive = l.material.emissiveFactor * l.options.exposure;
    if (glm::any(glm::greaterThan(emissive, glm::vec3(1.0f))))
        l.result.notes.push_back("emission above 1 (factor x strength x exposure) is clamped to 1, as every "
                                 "colour a stage holds");
    const glm::vec4 value(glm::min(emissive, glm::vec3(1.0f)), 1.0f);
    if (!add) {
        l.t.primary = PrimaryColor::Material;
        l.t.material.diffuse = value;
        if (l.key.has(MaterialSlot::Emissive))
            l.t.stages.push_back(
                textureStage(l.scene, l.material, MaterialSlot::Emissive,
                             combined(rgb(CombineFunction::Modulate, kTexture, kPrevious),
                                      alpha(CombineFunction::Replace, kConstant), glm::vec4(1.0f))));
        return;
    }
    if (l.key.has(MaterialSlot::Emissive)) {
        ExtraPass pass{.name = "emissive", .primary = PrimaryColor::Material};
        pass.stages.push_back(textureStage(l.scene, l.material, MaterialSlot::Emissive,
                                           combined(rgb(CombineFunction::Modulate, kTexture, kConstant),
                                                    alpha(CombineFunction::Replace, kConstant), value)));
        l.t.passes.push_back(std::move(pass));
        l.t.stages.push_back(readPass("emissive", rgb(CombineFunction::Add, kTexture, kPrevious)));
    } else if (glm::any(glm::greaterThan(emissive, glm::vec3(0.0f)))) {
        l.t.stages.push_back(
            constantStage(combined(rgb(CombineFunction::Add, kConstant, kPrevious), kKeepAlpha, value)));
    }
}

// The normal texture as the supplied-normal-map bump variant, where the bump stage can read it.
void addNormalTexture(Lowering& l) {
    if (!l.key.has(MaterialSlot::Normal)) return;
    const MaterialTexture& normal = l.material.slot(MaterialSlot::Normal);
    if (normal.texCoord != 0 || normal.transformed) {
        l.result.notes.push_back(
            "normalTexture reads TEXCOORD_" + std::to_string(normal.texCoord) +
            (normal.transformed ? " through KHR_texture_transform" : "") +
            ": the bump stage reads TEXCOORD_0 untransformed only, so the normal is not bumped");
        return;
    }
    l.t.bump.variant = BumpVariant::SuppliedNormalMap;
    l.t.bump.normalMap = suppliedSource(l.scene, normal, ColorSpace::Linear);
    l.t.bump.sampler = l.scene.textures[static_cast<std::size_t>(normal.texture)].sampler;
    l.t.bump.scale = l.material.normalScale;
    l.t.bump.storage = BumpStorage::Rg16F;
}

// The pre-lit texture in place of base colour x light map: its colour, at the exposure, with the base
// colour's alpha where the material is not opaque.
void addPrelit(Lowering& l) {
    l.t.primary = PrimaryColor::Material;
    l.t.material.diffuse = glm::vec4(1.0f, 1.0f, 1.0f, l.material.baseColorFactor.a);
    l.t.material.colorMaterial = false;
    const bool opaque = l.key.alphaMode == AlphaMode::Opaque;
    Stage prelit =
        combined(rgb(CombineFunction::Replace, kTexture),
                 opaque ? alpha(CombineFunction::Replace, kConstant) : kKeepAlpha, glm::vec4(1.0f));
    prelit.texture = prelitSource(l.scene, l.primitive);
    prelit.sampler = l.scene.textures[static_cast<std::size_t>(l.material.lightmap.texture)].sampler;
    prelit.texCoord.source = l.material.lightmap.texCoord == 1 ? TexCoordSource::Uv1 : TexCoordSource::Uv0;
    prelit.textureMatrix = textureMatrixOf(l.material.lightmap.transform);
    l.t.stages.push_back(prelit);
    if (!opaque && l.key.has(MaterialSlot::BaseColor))
        l.t.stages.push_back(textureStage(l.scene, l.material, MaterialSlot::BaseColor,
                                          combined(rgb(CombineFunction::Replace, kPrevious),
                                                   alpha(CombineFunction::Modulate, kTexture, kPrevious))));
    if (l.options.exposure != 1.0f) l.t.stages.push_back(exposureStage(l.options.exposure));
    l.result.notes.push_back(
        "light map pre-lit: base colour x E / pi baked over TEXCOORD_" +
        std::to_string(l.material.lightmap.texCoord) +
        " at the light map's resolution (detail of the base colour finer than its texels "
        "is lost)");
}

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
        const glm::vec4 factors(0.0f, l.material.roughnessFactor, l.material.metallicFactor, 1.0f);
        Stage lit = combined(rgb(CombineFunction::MetallicRoughness, kPrevious, kTexture, kConstant),
                             kKeepAlpha, factors);
        l.t.stages.push_back(l.key.has(MaterialSlot::MetallicRoughness)
                                 ? textureStage(l.scene, l.material, MaterialSlot::MetallicRoughness, lit)
                                 : constantStage(lit));
    }
    addOcclusion(l);
    addEmission(l);
    addNormalTexture(l);
}

// The lecture's techniques on the material (see the header).
void lowerClassic(Lowering& l) {
    const bool prelit = l.lightmapped && l.options.prelit;
    if (prelit)
        addPrelit(l);
    else
        addBaseColor(l, l.key.unlit);
    if (l.key.unlit) return;
    const float exposure = l.options.exposure;
    const float roughness = std::clamp(l.material.roughnessFactor, 0.0f, 1.0f);
    const float metalness = std::clamp(l.material.metallicFactor, 0.0f, 1.0f);
    const bool mrTexture = l.key.has(MaterialSlot::MetallicRoughness);
    // The diffuse term lit by the frame's light (times the exposure: the renderer scales the light), with
    // COLOR_0 as the diffuse colour where the mesh has it.
    // A light map is the light instead (the lecture's light mapping).
    if (!l.lightmapped) l.t.primary = PrimaryColor::DiffusePerPixel;
    l.t.material.colorMaterial = l.key.vertexColor;
    // Blinn-Phong's exponent for a GGX roughness (alpha = roughness^2): 2 / alpha^2 - 2, kept in range.
    const float alphaRoughness = std::max(roughness * roughness, 0.03f);
    l.t.material.shininess = std::clamp(2.0f / (alphaRoughness * alphaRoughness) - 2.0f, 1.0f, 2048.0f);
    l.t.material.specular = glm::vec3(1.0f);
    if (l.lightmapped && !prelit) addLightmap(l);

    if (metalness > 0.0f && !l.options.reflection) {
        l.result.notes.push_back("metallic, but no environment is given to reflect: drawn as a dielectric");
    } else if (metalness > 0.0f) {
        // The reflection times the base colour, metalness in its alpha, INTERPOLATEd in.
        ExtraPass pass{.name = "reflection",
                       .primary = l.key.vertexColor ? PrimaryColor::VertexColor : PrimaryColor::Material};
        Stage mirror = combined(rgb(CombineFunction::Modulate, kTexture, kPrevious),
                                alpha(CombineFunction::Replace, kConstant), glm::vec4(0, 0, 0, metalness));
        mirror.texture = *l.options.reflection;
        mirror.texCoord.source = TexCoordSource::EnvironmentCube;
        mirror.sampler = SamplerDesc::bilinear();
        pass.stages.push_back(mirror);
        if (l.key.has(MaterialSlot::BaseColor))
            pass.stages.push_back(
                textureStage(l.scene, l.material, MaterialSlot::BaseColor,
                             combined(rgb(CombineFunction::Modulate, kTexture, kPrevious), kKeepAlpha)));
        if (mrTexture)
            pass.stages.push_back(
                channelStage(l, MaterialSlot::MetallicRoughness, 2, BaseFormat::Intensity,
                             combined(rgb(CombineFunction::Replace, kPrevious),
                                      alpha(CombineFunction::Modulate, kTexture, kPrevious))));
        if (exposure != 1.0f) pass.stages.push_back(exposureStage(exposure));
        l.t.passes.push_back(std::move(pass));
        CombineChannel interpolate = rgb(CombineFunction::Interpolate, kTexture, kPrevious, kTexture);
        interpolate.operands[2] = Operand::SrcAlpha;
        l.t.stages.push_back(readPass("reflection", interpolate));
        l.result.notes.push_back("the reflection is the environment as a mirror: roughness does not blur it");
    }
    addOcclusion(l);
    // The gloss map: 1 - roughness (the factor times the texture's G) scales the highlight.
    if (roughness < 1.0f || mrTexture) {
        ExtraPass pass{.name = "gloss", .primary = PrimaryColor::SpecularPerPixel};
        if (mrTexture) {
            pass.stages.push_back(channelStage(l, MaterialSlot::MetallicRoughness, 1, BaseFormat::Luminance,
                                               combined(rgb(CombineFunction::Modulate, kTexture, kConstant),
                                                        alpha(CombineFunction::Replace, kConstant),
                                                        glm::vec4(glm::vec3(roughness), 1.0f))));
            CombineChannel gloss = rgb(CombineFunction::Modulate, kPrevious, {SourceKind::PrimaryColor});
            gloss.operands[0] = Operand::OneMinusSrcColor;
            pass.stages.push_back(constantStage(combined(gloss, kKeepAlpha)));
        } else {
            pass.stages.push_back(constantStage(combined(rgb(CombineFunction::Modulate, kConstant, kPrevious),
                                                         alpha(CombineFunction::Replace, kConstant),
                                                         glm::vec4(glm::vec3(1.0f - roughness), 1.0f))));
        }
        l.t.passes.push_back(std::move(pass));
        l.t.stages.push_back(readPass("gloss", rgb(CombineFunction::Add, kTexture, kPrevious)));
    }
    addEmission(l);
    addNormalTexture(l);
}

// The one input a debug view shows, as an opaque colour (MASK keeps its test on the base colour's alpha).
void lowerDebugView(Lowering& l) {
    const ViewDebug view = l.options.look.debug;
    const glm::vec4 factor = l.material.baseColorFactor;
    const auto value = [&](float v) {
        l.t.primary = PrimaryColor::Material;
        l.t.material.diffuse = glm::vec4(glm::vec3(std::clamp(v, 0.0f, 1.0f)), 1.0f);
    };
    switch (view) {
    case ViewDebug::None:
    case ViewDebug::BaseColor:
        addBaseColor(l, false);
        break;
    case ViewDebug::Normal:
        l.t.primary = PrimaryColor::SurfaceNormal;
        addNormalTexture(l);
        break;
    case ViewDebug::Metallic:
    case ViewDebug::Roughness: {
        const bool metallic = view == ViewDebug::Metallic;
        value(metallic ? l.material.metallicFactor : l.material.roughnessFactor);
        if (l.key.has(MaterialSlot::MetallicRoughness))
            l.t.stages.push_back(
                channelStage(l, MaterialSlot::MetallicRoughness, metallic ? 2 : 1, BaseFormat::Luminance,
                             combined(rgb(CombineFunction::Modulate, kTexture, kPrevious), kKeepAlpha)));
        break;
    }
    case ViewDebug::Occlusion:
        value(1.0f);
        addOcclusion(l);
        break;
    case ViewDebug::Emissive:
        addEmission(l, false);
        break;
    case ViewDebug::TexCoord0:
        l.t.primary = PrimaryColor::SurfaceTexCoord0;
        break;
    case ViewDebug::TexCoord1:
        l.t.primary = PrimaryColor::SurfaceTexCoord1;
        break;
    case ViewDebug::Lightmap:
        value(1.0f);
        if (l.lightmapped) addLightmap(l);
        break;
    }
    // The alpha MASK tests: the base colour texture's times the factor's (COLOR_0's alpha is left out).
    if (l.key.alphaMode == AlphaMode::Mask && view != ViewDebug::BaseColor) {
        const Stage coverage = combined(rgb(CombineFunction::Replace, kPrevious),
                                        alpha(CombineFunction::Modulate, kTexture, kConstant), factor);
        l.t.stages.push_back(l.key.has(MaterialSlot::BaseColor)
                                 ? textureStage(l.scene, l.material, MaterialSlot::BaseColor, coverage)
                                 : constantStage(coverage));
    }
}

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
