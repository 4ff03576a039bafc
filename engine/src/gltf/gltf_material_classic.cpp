#include "gltf/material_lowering.hpp"

#include <algorithm>

namespace texgraph::material_lowering {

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
        l.result.notes.emplace_back(
            "metallic, but no environment is given to reflect: drawn as a dielectric");
    } else if (metalness > 0.0f) {
        // The reflection times the base colour, metalness in its alpha, INTERPOLATEd in.
        ExtraPass pass{.name = "reflection",
                       .primary = l.key.vertexColor ? PrimaryColor::VertexColor : PrimaryColor::Material};
        Stage mirror = combined(rgb(CombineFunction::Modulate, kTexture, kPrevious),
                                alpha(CombineFunction::Replace, kConstant), glm::vec4(0, 0, 0, metalness));
        mirror.texture = *l.options.reflection;
        mirror.texCoord.source = TexCoordSource::EnvironmentCube;
        // The reflected direction is the world's (glTF's, +y up): into the map's frame, as the image lighting
        // and the background turn it.
        mirror.textureMatrix = glm::mat4(environmentFromWorld(l.options.environmentYawDegrees));
        mirror.sampler = SamplerDesc::bilinear();
        pass.stages.push_back(mirror);
        if (l.key.has(MaterialSlot::BaseColor))
            pass.stages.push_back(
                textureStage(l.scene, l.material, MaterialSlot::BaseColor,
                             combined(rgb(CombineFunction::Modulate, kTexture, kPrevious), kKeepAlpha)));
        if (mrTexture)
            pass.stages.push_back(
                textureStage(l.scene, l.material, MaterialSlot::MetallicRoughness,
                             combined(rgb(CombineFunction::Replace, kPrevious),
                                      alpha(CombineFunction::Modulate, kTexture, kPrevious)),
                             BaseFormat::Intensity, 2));
        const float reflected = exposure * l.options.environmentIntensity;
        if (reflected != 1.0f) pass.stages.push_back(exposureStage(reflected));
        l.t.passes.push_back(std::move(pass));
        CombineChannel interpolate = rgb(CombineFunction::Interpolate, kTexture, kPrevious, kTexture);
        interpolate.operands[2] = Operand::SrcAlpha;
        l.t.stages.push_back(readPass("reflection", interpolate));
        l.result.notes.emplace_back(
            "the reflection is the environment as a mirror: roughness does not blur it");
    }
    addOcclusion(l);
    // The gloss map: 1 - roughness (the factor times the texture's G) scales the highlight.
    if (roughness < 1.0f || mrTexture) {
        ExtraPass pass{.name = "gloss", .primary = PrimaryColor::SpecularPerPixel};
        if (mrTexture) {
            pass.stages.push_back(textureStage(l.scene, l.material, MaterialSlot::MetallicRoughness,
                                               combined(rgb(CombineFunction::Modulate, kTexture, kConstant),
                                                        alpha(CombineFunction::Replace, kConstant),
                                                        glm::vec4(glm::vec3(roughness), 1.0f)),
                                               BaseFormat::Luminance, 1));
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

} // namespace texgraph::material_lowering
