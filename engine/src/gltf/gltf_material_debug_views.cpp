#include "gltf/material_lowering.hpp"

#include <algorithm>

namespace texgraph::material_lowering {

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
                textureStage(l.scene, l.material, MaterialSlot::MetallicRoughness,
                             combined(rgb(CombineFunction::Modulate, kTexture, kPrevious), kKeepAlpha),
                             BaseFormat::Luminance, metallic ? 2 : 1));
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

} // namespace texgraph::material_lowering
