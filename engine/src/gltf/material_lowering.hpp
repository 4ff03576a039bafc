// The pieces every lowering of a glTF material to a technique is made of (material_technique.hpp): stage
// builders, the primitive being lowered, and the parts of a material (base colour, light map, occlusion,
// emission, normal texture, pre-lit texture) that each look (metallic-roughness, classic, the debug views)
// assembles.
#pragma once

#include "texgraph/material_technique.hpp"

#include <string>

namespace texgraph::material_lowering {

inline constexpr CombineSource kTexture{SourceKind::Texture};
inline constexpr CombineSource kPrevious{SourceKind::Previous};
inline constexpr CombineSource kConstant{SourceKind::Constant};

inline CombineChannel rgb(CombineFunction function, CombineSource a0, CombineSource a1 = kPrevious,
                          CombineSource a2 = kConstant) {
    return {.function = function,
            .sources = {a0, a1, a2},
            .operands = {Operand::SrcColor, Operand::SrcColor, Operand::SrcColor}};
}

inline CombineChannel alpha(CombineFunction function, CombineSource a0, CombineSource a1 = kPrevious,
                            CombineSource a2 = kConstant) {
    return {.function = function,
            .sources = {a0, a1, a2},
            .operands = {Operand::SrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha}};
}

inline const CombineChannel kKeepAlpha = alpha(CombineFunction::Replace, kPrevious);

inline Stage combined(CombineChannel rgbChannel, CombineChannel alphaChannel,
                      glm::vec4 constant = glm::vec4(0.0f)) {
    Stage stage;
    stage.mode = EnvMode::Combine;
    stage.combine = {.rgb = rgbChannel, .alpha = alphaChannel};
    stage.constant = constant;
    return stage;
}

// For stages whose arguments are a constant and PREVIOUS: every stage has a texture, and one texel of white
// costs nothing to sample (the unused sample is compiled away).
inline TextureSource whiteTexel() {
    TextureSource white;
    white.kind = TextureSource::Kind::Procedural;
    white.procedural = {.size = 1, .cells = 1, .colorA = glm::vec4(1.0f), .colorB = glm::vec4(1.0f)};
    white.colorSpace = ColorSpace::Linear;
    white.mipmaps = false;
    return white;
}

// KHR_texture_transform's affine 3x3 on (u, v, 1) as the texture matrix on (s, t, r, q).
inline glm::mat4 textureMatrixOf(const glm::mat3& m) {
    glm::mat4 matrix(1.0f);
    matrix[0][0] = m[0][0];
    matrix[0][1] = m[0][1];
    matrix[1][0] = m[1][0];
    matrix[1][1] = m[1][1];
    matrix[3][0] = m[2][0];
    matrix[3][1] = m[2][1];
    return matrix;
}

// The texture's image as a SUPPLIED source: whole, or its channel `channel` alone (read as `format`).
inline TextureSource suppliedSource(const ViewScene& scene, const MaterialTexture& texture, ColorSpace space,
                                    BaseFormat format = BaseFormat::Rgba, int channel = -1) {
    const ViewTexture& viewTexture = scene.textures[static_cast<std::size_t>(texture.texture)];
    TextureSource source;
    source.kind = TextureSource::Kind::Supplied;
    source.path = suppliedImageName({.image = viewTexture.image, .channel = channel});
    source.baseFormat = format;
    source.colorSpace = space;
    source.mipmaps = viewTexture.sampler.mipMode != MipMode::None; // the analysis's rule: level 0 otherwise
    return source;
}

// A stage reading `texture` (in colour space `space`; one channel of it alone, for a `channel` of 0 to 3:
// LUMINANCE puts it in the colour, INTENSITY in the alpha too) through its sampler, UV set and transform.
inline Stage textureStage(const ViewScene& scene, const MaterialTexture& texture, ColorSpace space,
                          Stage stage, BaseFormat format = BaseFormat::Rgba, int channel = -1) {
    stage.texture = suppliedSource(scene, texture, space, format, channel);
    stage.sampler = scene.textures[static_cast<std::size_t>(texture.texture)].sampler;
    stage.texCoord.source = texture.texCoord == 1 ? TexCoordSource::Uv1 : TexCoordSource::Uv0;
    stage.textureMatrix = textureMatrixOf(texture.transform);
    return stage;
}

inline Stage textureStage(const ViewScene& scene, const ViewMaterial& material, MaterialSlot slot,
                          Stage stage, BaseFormat format = BaseFormat::Rgba, int channel = -1) {
    return textureStage(scene, material.slot(slot), materialSlotColorSpace(slot), stage, format, channel);
}

inline Stage constantStage(Stage stage) {
    stage.texture = whiteTexel();
    stage.sampler = SamplerDesc::nearest(Wrap::Repeat);
    return stage;
}

inline std::string materialName(const ViewScene& scene, const ViewPrimitive& primitive) {
    if (primitive.material < 0) return "default material";
    const ViewMaterial& material = scene.materials[static_cast<std::size_t>(primitive.material)];
    return material.name.empty() ? "material " + std::to_string(primitive.material) : material.name;
}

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

// A factor as stages can apply it: a stage holds at most 1 and scales by 1, 2 or 4 (RGB_SCALE, as light
// maps were stored at half or quarter intensity), so a factor is a scale times the rest, a constant (clamped
// to 1 above 4 in all).
struct StageFactor {
    int scale = 1;
    float rest = 1.0f;
};

StageFactor stageFactor(float value);

// PREVIOUS's colour times `value` (at most 1).
Stage multiplyByConstant(float value);

// PREVIOUS's colour times the exposure, in one stage (an exposure above 4 is clamped to 4).
Stage exposureStage(float exposure);

// factor x COLOR_0 as the primary colour (the mesh carries the product), times the base colour texture;
// alpha 1 for OPAQUE. Unlit colours carry the exposure as well.
void addBaseColor(Lowering& l, bool unlit);

// MODULATE by E / pi: the radiance a white Lambertian surface sends under the light map's irradiance E,
// at the exposure.
void addLightmap(Lowering& l);

// MODULATE by the occlusion texture's red channel: 1 + s (o - 1) for a strength s below 1.
void addOcclusion(Lowering& l);

// A stage combining an extra pass's result at the same fragment into the chain.
Stage readPass(const std::string& pass, CombineChannel rgbChannel);

// The emission: the texture times the factor (an extra pass), or the factor alone, ADDed; `add` false: the
// emission is the colour.
void addEmission(Lowering& l, bool add = true);

// The normal texture as the supplied-normal-map bump variant, where the bump stage can read it.
void addNormalTexture(Lowering& l);

// The pre-lit texture in place of base colour x light map: its colour, at the exposure, with the base
// colour's alpha where the material is not opaque.
void addPrelit(Lowering& l);

// The lit surface (gltf_material_layers.cpp): METALLIC_ROUGHNESS, or with KHR_materials_specular or
// _transmission SPECULAR_METALLIC_ROUGHNESS and the transmission's pass, then KHR_materials_sheen's layer.
void addLitSurface(Lowering& l);
// KHR_materials_clearcoat's layer over everything before it (emission included, as the extension says);
// after the normal texture is lowered, whose bump the coat may share.
void addClearcoatLayer(Lowering& l);

// The looks: the glTF BRDF under the image lighting (or a light map); the lecture's techniques; the one
// input a debug view shows.
void lowerMetallicRoughness(Lowering& l);
void lowerClassic(Lowering& l);
void lowerDebugView(Lowering& l);

} // namespace texgraph::material_lowering
