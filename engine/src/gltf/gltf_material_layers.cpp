// The lit part of a glTF material with its extensions, as stages and extra passes of the pass graph: the
// surface (METALLIC_ROUGHNESS, or SPECULAR_METALLIC_ROUGHNESS where KHR_materials_specular or _transmission
// gives the dielectric's Fresnel), KHR_materials_transmission as an extra pass of the same surface with its
// diffuse lobe lit through it, INTERPOLATEd in by the transmission, then KHR_materials_sheen and _clearcoat
// as layers over what is below. A parameter a lit function reads is a constant where the material has only
// factors, and an extra pass that multiplies texture and factor where it has a texture (a stage reads one
// texture and one constant). The variant key holds a layer's textures only where the layer is drawn
// (view_analysis.cpp), so a texture the key has is one to lower.
#include "gltf/material_lowering.hpp"
#include "texgraph/image_lighting.hpp"

#include <algorithm>
#include <cmath>

namespace texgraph::material_lowering {
namespace {

// (specular weight, roughness, metallic): glTF's factors times KHR_materials_specular's texture alpha and the
// metallic-roughness texture's green and blue.
struct SurfaceParameters {
    glm::vec3 factors;
    bool pass = false; // false: `factors` as a constant
};

SurfaceParameters surfaceParameters(Lowering& l) {
    const float weight = l.material.specular ? l.material.specular->factor : 1.0f;
    const glm::vec3 factors(weight, l.material.roughnessFactor, l.material.metallicFactor);
    const bool metalRoughTexture = l.key.has(MaterialSlot::MetallicRoughness);
    const bool specularTexture = l.key.has(MaterialSlot::Specular);
    if (!metalRoughTexture && !specularTexture) return {factors, false};
    ExtraPass pass{.name = "surface", .primary = PrimaryColor::Material};
    // (0, g x roughness, b x metallic), then the weight into red: INTERPOLATE(alpha, PREVIOUS, (w, 0, 0))
    // is alpha x w in red (PREVIOUS's red is 0) and PREVIOUS elsewhere.
    const glm::vec4 roughMetal(0.0f, factors.y, factors.z, 1.0f);
    const CombineChannel one = alpha(CombineFunction::Replace, kConstant);
    pass.stages.push_back(
        metalRoughTexture
            ? textureStage(l.scene, l.material, MaterialSlot::MetallicRoughness,
                           combined(rgb(CombineFunction::Modulate, kTexture, kConstant), one, roughMetal))
            : constantStage(combined(rgb(CombineFunction::Replace, kConstant), one, roughMetal)));
    const glm::vec4 weightInRed(factors.x, 0.0f, 0.0f, 1.0f);
    if (specularTexture) {
        CombineChannel interpolate = rgb(CombineFunction::Interpolate, kTexture, kPrevious, kConstant);
        interpolate.operands[0] = Operand::SrcAlpha;
        pass.stages.push_back(textureStage(l.scene, l.material, MaterialSlot::Specular,
                                           combined(interpolate, kKeepAlpha, weightInRed)));
    } else {
        pass.stages.push_back(constantStage(
            combined(rgb(CombineFunction::Add, kPrevious, kConstant), kKeepAlpha, weightInRed)));
    }
    l.t.passes.push_back(std::move(pass));
    return {factors, true};
}

// The dielectric's F0 colour as an extra pass "dielectricF0": F0 from the ior times KHR_materials_specular's
// colour (and its texture), at most 1 (a stage's clamp is the extension's min).
void addDielectricF0Pass(Lowering& l) {
    const double inverseIor = l.material.ior ? 1.0 / *l.material.ior : 0.0;
    const glm::vec3 color = l.material.specular ? l.material.specular->color : glm::vec3(1.0f);
    const glm::vec3 f0 = static_cast<float>(dielectricF0(inverseIor)) * color;
    ExtraPass pass{.name = "dielectricF0", .primary = PrimaryColor::Material};
    const CombineChannel one = alpha(CombineFunction::Replace, kConstant);
    if (l.key.has(MaterialSlot::SpecularColor)) {
        // F0 x colour reaches 1 x 4 only through RGB_SCALE: the constant is the rest.
        const StageFactor factor = stageFactor(std::max({f0.r, f0.g, f0.b, 1e-30f}));
        Stage stage =
            combined(rgb(CombineFunction::Modulate, kTexture, kConstant), one,
                     glm::vec4(glm::min(f0 / static_cast<float>(factor.scale), glm::vec3(1.0f)), 1));
        stage.combine.rgb.scale = factor.scale;
        if (factor.rest > 1.0f)
            l.result.notes.emplace_back("KHR_materials_specular: F0 x specularColorFactor is above 4 and is "
                                        "clamped to 4 before the texture multiplies it");
        pass.stages.push_back(textureStage(l.scene, l.material, MaterialSlot::SpecularColor, stage));
    } else {
        pass.stages.push_back(constantStage(combined(rgb(CombineFunction::Replace, kConstant), one,
                                                     glm::vec4(glm::min(f0, glm::vec3(1.0f)), 1.0f))));
    }
    l.t.passes.push_back(std::move(pass));
}

// The stages of the main chain up to and including the lit one, with the lit function `function`: what the
// transmission pass repeats.
std::vector<Stage> surfaceChain(const Lowering& l, CombineFunction function) {
    std::vector<Stage> stages = l.t.stages;
    stages.back().combine.rgb.function = function;
    return stages;
}

// KHR_materials_volume's absorption over the thickness: attenuationColor^(thickness / distance).
std::optional<glm::vec3> volumeAttenuation(Lowering& l) {
    if (!l.material.volume) return std::nullopt;
    const ViewMaterial::Volume& volume = *l.material.volume;
    if (l.key.has(MaterialSlot::Transmission) || volume.thickness > 0.0f)
        l.result.notes.emplace_back("KHR_materials_volume: the surface is drawn thin-walled (light passes "
                                    "straight through, unbent); thicknessFactor only sets the absorption" +
                                    std::string(" (thicknessTexture not read)"));
    if (volume.thickness <= 0.0f || volume.attenuationDistance <= 0.0f) return std::nullopt;
    const float exponent = volume.thickness / volume.attenuationDistance;
    return glm::pow(glm::max(volume.attenuationColor, glm::vec3(0.0f)), glm::vec3(exponent));
}

// KHR_materials_transmission: pass "transmitted" is the surface with its diffuse lobe lit through it (and
// tinted by the volume's absorption, on the base colour: exact where the material is not metallic), its
// alpha the transmission; the chain INTERPOLATEs it in by that alpha.
void addTransmission(Lowering& l) {
    const float factor = *l.material.transmission;
    ExtraPass pass{.name = "transmitted",
                   .stages = surfaceChain(l, CombineFunction::TransmittedMetallicRoughness),
                   .primary = l.t.primary};
    if (const auto attenuation = volumeAttenuation(l))
        pass.stages.insert(pass.stages.end() - 1,
                           constantStage(combined(rgb(CombineFunction::Modulate, kPrevious, kConstant),
                                                  kKeepAlpha, glm::vec4(*attenuation, 1.0f))));
    const CombineChannel keep = rgb(CombineFunction::Replace, kPrevious);
    pass.stages.push_back(
        l.key.has(MaterialSlot::Transmission)
            ? textureStage(l.scene, l.material, MaterialSlot::Transmission,
                           combined(keep, alpha(CombineFunction::Modulate, kTexture, kConstant),
                                    glm::vec4(0.0f, 0.0f, 0.0f, factor)),
                           BaseFormat::Intensity, 0)
            : constantStage(combined(keep, alpha(CombineFunction::Replace, kConstant),
                                     glm::vec4(0.0f, 0.0f, 0.0f, factor))));
    l.t.passes.push_back(std::move(pass));
    CombineChannel mix = rgb(CombineFunction::Interpolate, kTexture, kPrevious, kTexture);
    mix.operands[2] = Operand::SrcAlpha;
    l.t.stages.push_back(readPass("transmitted", mix));
    l.result.notes.emplace_back("KHR_materials_transmission: thin-walled, lit by the environment straight "
                                "through the surface (what the scene has behind it is not seen; punctual "
                                "lights do not shine through)");
}

// KHR_materials_sheen: SHEEN of the colour (RGB) and roughness (alpha), from a constant or pass "sheen".
void addSheen(Lowering& l) {
    const ViewMaterial::Sheen& sheen = *l.material.sheen;
    const glm::vec4 value(sheen.color, sheen.roughness);
    CombineChannel layer = rgb(CombineFunction::Sheen, kPrevious, kConstant, kConstant);
    layer.operands[2] = Operand::SrcAlpha;
    const bool colorTexture = l.key.has(MaterialSlot::SheenColor),
               roughnessTexture = l.key.has(MaterialSlot::SheenRoughness);
    if (!colorTexture && !roughnessTexture) {
        l.t.stages.push_back(constantStage(combined(layer, kKeepAlpha, value)));
        return;
    }
    ExtraPass pass{.name = "sheen", .primary = PrimaryColor::Material};
    const CombineChannel constantAlpha = alpha(CombineFunction::Replace, kConstant);
    pass.stages.push_back(
        colorTexture
            ? textureStage(
                  l.scene, l.material, MaterialSlot::SheenColor,
                  combined(rgb(CombineFunction::Modulate, kTexture, kConstant), constantAlpha, value))
            : constantStage(combined(rgb(CombineFunction::Replace, kConstant), constantAlpha, value)));
    if (roughnessTexture)
        pass.stages.push_back(textureStage(l.scene, l.material, MaterialSlot::SheenRoughness,
                                           combined(rgb(CombineFunction::Replace, kPrevious),
                                                    alpha(CombineFunction::Modulate, kTexture, kPrevious))));
    l.t.passes.push_back(std::move(pass));
    layer.sources[1] = layer.sources[2] = kTexture;
    l.t.stages.push_back(readPass("sheen", layer));
}

// Whether the coat has the base's normal: its normal texture is the normal texture, read the same way.
bool coatSharesNormal(const Lowering& l) {
    const MaterialTexture& coat = l.material.slot(MaterialSlot::ClearcoatNormal);
    const MaterialTexture& base = l.material.slot(MaterialSlot::Normal);
    return l.t.bump.variant == BumpVariant::SuppliedNormalMap && coat.texture == base.texture &&
           coat.texCoord == base.texCoord && coat.transform == base.transform &&
           l.material.clearcoat->normalScale == l.material.normalScale;
}

// KHR_materials_clearcoat: CLEARCOAT of (strength, roughness, normal) from a constant or pass "clearcoat".
// Called after the normal texture is lowered, so the coat knows whether the shading normal is its own. A
// normal map of the coat's own is read by a stage of its own just before (its texel the coat's Arg2).
void addClearcoat(Lowering& l) {
    const ViewMaterial::Clearcoat& coat = *l.material.clearcoat;
    float normal = 0.0f; // the surface's unbumped normal
    CombineSource coatTexel = kConstant;
    if (l.key.has(MaterialSlot::ClearcoatNormal)) {
        if (coatSharesNormal(l)) {
            normal = 1.0f;
        } else {
            normal = 0.5f;
            coatTexel = {SourceKind::TextureUnit, static_cast<int>(l.t.stages.size())};
            l.t.stages.push_back(
                textureStage(l.scene, l.material, MaterialSlot::ClearcoatNormal,
                             combined(rgb(CombineFunction::Replace, kPrevious), kKeepAlpha)));
            if (coat.normalScale != 1.0f)
                l.result.notes.emplace_back("KHR_materials_clearcoat: clearcoatNormalTexture's scale " +
                                            std::to_string(coat.normalScale) + " is taken as 1");
        }
    }
    const CombineChannel layer = rgb(CombineFunction::Clearcoat, kPrevious, kConstant, coatTexel);
    const bool strengthTexture = l.key.has(MaterialSlot::Clearcoat),
               roughnessTexture = l.key.has(MaterialSlot::ClearcoatRoughness);
    if (!strengthTexture && !roughnessTexture) {
        l.t.stages.push_back(
            constantStage(combined(layer, kKeepAlpha, glm::vec4(coat.factor, coat.roughness, normal, 1))));
        return;
    }
    // (red x strength, 0, 0), then INTERPOLATE(texture, PREVIOUS, (0, roughness, 0)) puts green x roughness
    // in green (PREVIOUS's is 0) and keeps the rest; then the normal's choice in blue.
    ExtraPass pass{.name = "clearcoat", .primary = PrimaryColor::Material};
    const CombineChannel one = alpha(CombineFunction::Replace, kConstant);
    const glm::vec4 strength(coat.factor, 0.0f, 0.0f, 1.0f), roughness(0.0f, coat.roughness, 0.0f, 1.0f);
    pass.stages.push_back(
        strengthTexture
            ? textureStage(l.scene, l.material, MaterialSlot::Clearcoat,
                           combined(rgb(CombineFunction::Modulate, kTexture, kConstant), one, strength))
            : constantStage(combined(rgb(CombineFunction::Replace, kConstant), one, strength)));
    pass.stages.push_back(
        roughnessTexture
            ? textureStage(l.scene, l.material, MaterialSlot::ClearcoatRoughness,
                           combined(rgb(CombineFunction::Interpolate, kTexture, kPrevious, kConstant),
                                    kKeepAlpha, roughness))
            : constantStage(
                  combined(rgb(CombineFunction::Add, kPrevious, kConstant), kKeepAlpha, roughness)));
    if (normal > 0.0f)
        pass.stages.push_back(constantStage(combined(rgb(CombineFunction::Add, kPrevious, kConstant),
                                                     kKeepAlpha, glm::vec4(0, 0, normal, 1))));
    l.t.passes.push_back(std::move(pass));
    CombineChannel fromPass = layer;
    fromPass.sources[1] = kTexture;
    l.t.stages.push_back(readPass("clearcoat", fromPass));
}

} // namespace

void addLitSurface(Lowering& l) {
    if (!l.key.specular && !l.key.transmission) {
        // Red: 1 / the dielectric's index of refraction (KHR_materials_ior), in [0.1, 1] as a stage constant
        // must be; 0 for glTF's default of 1.5.
        const glm::vec4 factors(l.material.ior ? 1.0f / *l.material.ior : 0.0f, l.material.roughnessFactor,
                                l.material.metallicFactor, 1.0f);
        Stage lit = combined(rgb(CombineFunction::MetallicRoughness, kPrevious, kTexture, kConstant),
                             kKeepAlpha, factors);
        l.t.stages.push_back(l.key.has(MaterialSlot::MetallicRoughness)
                                 ? textureStage(l.scene, l.material, MaterialSlot::MetallicRoughness, lit)
                                 : constantStage(lit));
    } else {
        // SPECULAR_METALLIC_ROUGHNESS reads two parameters besides the base colour: the surface's (a
        // constant, or pass "surface" as its texture) and the dielectric's F0 colour (pass "dielectricF0":
        // as its texture, or through a stage at the chain's start where the surface pass is its texture).
        const SurfaceParameters surface = surfaceParameters(l);
        addDielectricF0Pass(l);
        Stage lit;
        if (surface.pass) {
            // A stage that passes PREVIOUS on reads the F0 pass, for the lit stage's TEXTURE0.
            l.t.stages.insert(l.t.stages.begin(),
                              readPass("dielectricF0", rgb(CombineFunction::Replace, kPrevious)));
            lit = readPass("surface", rgb(CombineFunction::SpecularMetallicRoughness, kPrevious, kTexture,
                                          CombineSource{SourceKind::TextureUnit, 0}));
        } else {
            lit = readPass("dielectricF0",
                           rgb(CombineFunction::SpecularMetallicRoughness, kPrevious, kConstant, kTexture));
            lit.constant = glm::vec4(surface.factors, 1.0f);
        }
        l.t.stages.push_back(lit);
        if (l.key.transmission) addTransmission(l);
    }
    if (l.key.sheen) addSheen(l);
}

void addClearcoatLayer(Lowering& l) {
    if (l.key.clearcoat) addClearcoat(l);
}

} // namespace texgraph::material_lowering
