#include "gltf/material_lowering.hpp"

#include <algorithm>

namespace texgraph::material_lowering {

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
        l.result.notes.emplace_back(
            "the light map's intensity / pi x exposure is above 4: its light is clamped");
    if (factor.rest != 1.0f) l.t.stages.push_back(multiplyByConstant(factor.rest));
    Stage light = combined(rgb(CombineFunction::Modulate, kTexture, kPrevious), kKeepAlpha);
    light.combine.rgb.scale = factor.scale;
    l.t.stages.push_back(textureStage(l.scene, l.material.lightmap, ColorSpace::Srgb, light));
    l.result.notes.emplace_back("light map (MOZ_lightmap, intensity " +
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
void addEmission(Lowering& l, bool add) {
    const glm::vec3 emissive = l.material.emissiveFactor * l.options.exposure;
    if (glm::any(glm::greaterThan(emissive, glm::vec3(1.0f))))
        l.result.notes.emplace_back(
            "emission above 1 (factor x strength x exposure) is clamped to 1, as every "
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
        l.result.notes.emplace_back(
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
    // Read as the light map is (its sampler, UV set and transform), from the baked texture.
    Stage prelit = textureStage(l.scene, l.material.lightmap, ColorSpace::Linear,
                                combined(rgb(CombineFunction::Replace, kTexture),
                                         opaque ? alpha(CombineFunction::Replace, kConstant) : kKeepAlpha,
                                         glm::vec4(1.0f)));
    prelit.texture = prelitSource(l.scene, l.primitive);
    l.t.stages.push_back(prelit);
    if (!opaque && l.key.has(MaterialSlot::BaseColor))
        l.t.stages.push_back(textureStage(l.scene, l.material, MaterialSlot::BaseColor,
                                          combined(rgb(CombineFunction::Replace, kPrevious),
                                                   alpha(CombineFunction::Modulate, kTexture, kPrevious))));
    if (l.options.exposure != 1.0f) l.t.stages.push_back(exposureStage(l.options.exposure));
    l.result.notes.emplace_back(
        "light map pre-lit: base colour x E / pi baked over TEXCOORD_" +
        std::to_string(l.material.lightmap.texCoord) +
        " at the light map's resolution (detail of the base colour finer than its texels "
        "is lost)");
}

} // namespace texgraph::material_lowering
