// The scene analysis: material features intersected with mesh attributes, one variant per distinct result.
#include "texgraph/view_analysis.hpp"

#include <algorithm>
#include <map>
#include <sstream>

namespace texgraph {
namespace {

// The shader define of each slot, in MaterialSlot order.

std::string plural(std::size_t count, const std::string& noun) {
    return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

// Decides one primitive's variant; `notes` receives why it is not simply its material's.
ViewVariantKey keyOf(const ViewScene& scene, const ViewPrimitive& primitive, ViewShading shading,
                     std::vector<std::string>& notes) {
    const ViewMaterial& material = scene.materialOf(primitive);
    ViewVariantKey key;
    key.shading = shading;
    key.alphaMode = material.alphaMode;
    key.doubleSided = material.doubleSided;
    key.unlit = material.unlit;
    key.vertexColor = primitive.hasColors;
    if (!primitive.hasNormals && !material.unlit) notes.push_back("flat normals: the mesh has no NORMAL");
    // The layers the pbr shading draws: only those that change the picture (a coat of strength 0, a black
    // sheen or no transmission are left out, and their textures never decoded).
    const bool lit = shading == ViewShading::Pbr && !material.unlit;
    key.clearcoat = lit && material.clearcoat && material.clearcoat->factor > 0.0f;
    key.sheen = lit && material.sheen && glm::any(glm::greaterThan(material.sheen->color, glm::vec3(0.0f)));
    key.transmission = lit && material.transmission && *material.transmission > 0.0f;
    key.specular = lit && material.specular.has_value();
    const bool layered = material.clearcoat || material.sheen || material.transmission || material.specular;
    if (layered && shading != ViewShading::Pbr)
        notes.push_back("KHR_materials_clearcoat, _sheen, _transmission and _specular are drawn by the pbr "
                        "shading only");
    const auto slotDrawn = [&](MaterialSlot slot) {
        switch (slot) {
        case MaterialSlot::Clearcoat:
        case MaterialSlot::ClearcoatRoughness:
        case MaterialSlot::ClearcoatNormal:
            return key.clearcoat;
        case MaterialSlot::SheenColor:
        case MaterialSlot::SheenRoughness:
            return key.sheen;
        case MaterialSlot::Transmission:
            return key.transmission;
        case MaterialSlot::Specular:
        case MaterialSlot::SpecularColor:
            return key.specular;
        default:
            return true;
        }
    };
    for (int s = 0; s < kMaterialSlotCount; ++s) {
        const auto slot = static_cast<MaterialSlot>(s);
        const MaterialTexture& texture = material.slot(slot);
        if (!texture.present() || !slotDrawn(slot)) continue;
        const std::string name = std::string(materialSlotName(slot)) + "Texture";
        if (material.unlit && slot != MaterialSlot::BaseColor) {
            notes.push_back(name + " not read: the material is unlit (KHR_materials_unlit)");
            continue;
        }
        if (texture.texCoord >= primitive.texCoordSets) {
            notes.push_back(name + " dropped: it reads TEXCOORD_" + std::to_string(texture.texCoord) +
                            ", which the mesh does not have");
            continue;
        }
        if (texture.texCoord > 1) {
            notes.push_back(name + " dropped: it reads TEXCOORD_" + std::to_string(texture.texCoord) +
                            "; texgraph-view draws sets 0 and 1 only");
            continue;
        }
        key.textures[static_cast<std::size_t>(s)] = true;
        key.secondTexCoord = key.secondTexCoord || texture.texCoord == 1;
        key.textureTransform = key.textureTransform || texture.transformed;
        if (slot == MaterialSlot::Normal && !primitive.hasTangents)
            notes.push_back("tangents generated from TEXCOORD_0: the mesh has none");
    }
    return key;
}

// A message's "<file>: " prefix dropped: the explanation names the file once, on its first line.
std::string withoutFile(const ViewScene& scene, const std::string& text) {
    const std::string prefix = scene.path.string() + ": ";
    return text.rfind(prefix, 0) == 0 ? text.substr(prefix.size()) : text;
}

} // namespace

std::string_view viewShadingName(ViewShading shading) {
    return shading == ViewShading::Pbr ? "pbr" : "classic";
}

std::string viewVariantName(const ViewVariantKey& key) {
    std::string name;
    auto add = [&](std::string_view part) { name += (name.empty() ? "" : "+") + std::string(part); };
    for (int s = 0; s < kMaterialSlotCount; ++s)
        if (key.textures[static_cast<std::size_t>(s)]) add(materialSlotName(static_cast<MaterialSlot>(s)));
    if (name.empty()) add("untextured");
    if (key.secondTexCoord) add("uv1");
    if (key.textureTransform) add("textureTransform");
    if (key.vertexColor) add("vertexColor");
    if (key.alphaMode != AlphaMode::Opaque) add(alphaModeName(key.alphaMode));
    if (key.doubleSided) add("doubleSided");
    if (key.unlit) add("unlit");
    // The layers by their extensions' names (the slots above are their textures).
    if (key.specular) add("KHR_materials_specular");
    if (key.transmission) add("KHR_materials_transmission");
    if (key.sheen) add("KHR_materials_sheen");
    if (key.clearcoat) add("KHR_materials_clearcoat");
    return std::string(viewShadingName(key.shading)) + " " + name;
}

ViewAnalysis analyseViewScene(const ViewScene& scene, ViewShading shading) {
    ViewAnalysis analysis;
    analysis.texturesUsed.assign(scene.textures.size(), false);
    analysis.imagesUsed.assign(scene.images.size(), false);
    analysis.imagesAsColor.assign(scene.images.size(), false);
    analysis.imagesAsData.assign(scene.images.size(), false);
    analysis.imagesMipmapped.assign(scene.images.size(), false);
    std::map<ViewVariantKey, int> variantOf;
    for (std::size_t p = 0; p < scene.primitives.size(); ++p) {
        const ViewPrimitive& primitive = scene.primitives[p];
        analysis.notes.emplace_back();
        const ViewVariantKey key = keyOf(scene, primitive, shading, analysis.notes.back());
        auto [found, inserted] = variantOf.try_emplace(key, static_cast<int>(analysis.variants.size()));
        if (inserted) analysis.variants.push_back({.key = key, .primitives = {}});
        analysis.variants[static_cast<std::size_t>(found->second)].primitives.push_back(static_cast<int>(p));
        analysis.primitiveVariant.push_back(found->second);
        analysis.needsBlendPass = analysis.needsBlendPass || key.alphaMode == AlphaMode::Blend;
        const ViewMaterial& material = scene.materialOf(primitive);
        const MaterialTexture& lightmap = material.lightmap;
        const bool lightmapped =
            lightmap.present() && lightmap.texCoord < std::min(primitive.texCoordSets, 2);
        analysis.lightmapped.push_back(lightmapped);
        if (lightmap.present() && !lightmapped)
            analysis.notes.back().push_back("MOZ_lightmap dropped: it reads TEXCOORD_" +
                                            std::to_string(lightmap.texCoord) + ", which the mesh does not have");
        if (lightmapped) {
            const auto texture = static_cast<std::size_t>(lightmap.texture);
            analysis.texturesUsed[texture] = true;
            analysis.imagesUsed[static_cast<std::size_t>(scene.textures[texture].image)] = true; // decoded
            analysis.notes.back().push_back("light map (MOZ_lightmap) on TEXCOORD_" +
                                            std::to_string(lightmap.texCoord) +
                                            ": base colour x E / pi in place of the environment's light "
                                            "(--lightmap off: the environment)");
        }
        for (int s = 0; s < kMaterialSlotCount; ++s) {
            if (!key.textures[static_cast<std::size_t>(s)]) continue;
            const auto texture =
                static_cast<std::size_t>(material.textures[static_cast<std::size_t>(s)].texture);
            analysis.texturesUsed[texture] = true;
            const auto image = static_cast<std::size_t>(scene.textures[texture].image);
            analysis.imagesUsed[image] = true;
            (materialSlotColorSpace(static_cast<MaterialSlot>(s)) == ColorSpace::Srgb
                 ? analysis.imagesAsColor
                 : analysis.imagesAsData)[image] = true;
            if (scene.textures[texture].sampler.mipMode != MipMode::None)
                analysis.imagesMipmapped[image] = true;
        }
    }
    return analysis;
}

std::string explainViewAnalysis(const ViewScene& scene, const ViewAnalysis& analysis) {
    std::ostringstream out;
    out << scene.path.filename().string() << ": " << plural(scene.primitives.size(), "primitive")
        << " drawn, " << plural(scene.materials.size(), "material") << ", "
        << plural(scene.textures.size(), "texture") << ", " << plural(scene.images.size(), "image") << "\n";
    for (const auto& name : scene.extensionsUsed) {
        const bool required =
            std::find(scene.extensionsRequired.begin(), scene.extensionsRequired.end(), name) !=
            scene.extensionsRequired.end();
        const GltfExtensionSupport* support = gltfExtensionSupport(name);
        out << "extension " << name << (required ? " (required)" : "") << ": "
            << (support ? std::string(support->use) : std::string("not implemented, ignored")) << "\n";
    }
    for (std::size_t v = 0; v < scene.materialVariants.size(); ++v)
        out << "material variant " << v << " \"" << scene.materialVariants[v] << "\""
            << (static_cast<int>(v) == scene.materialVariant ? ": drawn" : "") << "\n";
    for (std::size_t a = 0; a < scene.animations.size(); ++a) {
        const ViewAnimation& animation = scene.animations[a];
        out << "animation " << a << " \"" << animation.name
            << "\": " << plural(animation.channels.size(), "channel")
            << ", keys from " << animation.start << " to " << animation.end << " s (--time poses it)\n";
    }
    for (std::size_t l = 0; l < scene.lights.size(); ++l) {
        static constexpr const char* kTypes[] = {"directional", "point", "spot"};
        const ViewLight& light = scene.lights[l];
        out << "light " << l << " \"" << light.name << "\": " << kTypes[static_cast<int>(light.light.type)]
            << " (node " << light.node << "), intensity " << light.light.intensity
            << (light.light.type == PunctualLight::Type::Directional ? " lux" : " cd")
            << (l < static_cast<std::size_t>(kMaxPunctualLights)
                    ? ", lights the pbr shading"
                    : ", not drawn: the shading takes the first " + std::to_string(kMaxPunctualLights))
            << "\n";
    }
    for (std::size_t k = 0; k < scene.skins.size(); ++k)
        out << "skin " << k << (scene.skins[k].name.empty() ? "" : " \"" + scene.skins[k].name + "\"") << ": "
            << plural(scene.skins[k].joints.size(), "joint") << ", skinned on the CPU at each pose\n";
    for (std::size_t v = 0; v < analysis.variants.size(); ++v) {
        const ViewVariant& variant = analysis.variants[v];
        out << "variant " << v << ": " << viewVariantName(variant.key) << ", "
            << plural(variant.primitives.size(), "primitive") << "\n";
        for (const int p : variant.primitives) {
            const ViewPrimitive& primitive = scene.primitives[static_cast<std::size_t>(p)];
            const ViewMaterial& material = scene.materialOf(primitive);
            out << "  " << withoutFile(scene, primitive.name) << ", material \"" << material.name << "\"\n";
            for (const auto& note : analysis.notes[static_cast<std::size_t>(p)])
                out << "    " << note << "\n";
            if (primitive.deformation && !primitive.deformation->targets.empty())
                out << "    " << plural(primitive.deformation->targets.size(), "morph target")
                    << ", morphed on the CPU at each pose\n";
        }
    }
    for (std::size_t m = 0; m < scene.materials.size(); ++m) {
        const ViewMaterial& material = scene.materials[m];
        const auto& c = material.baseColorFactor;
        const auto& e = material.emissiveFactor;
        out << "material " << m << " \"" << material.name << "\": baseColorFactor (" << c.r << ", " << c.g << ", "
            << c.b << ", " << c.a << "), metallic " << material.metallicFactor << ", roughness "
            << material.roughnessFactor << ", emissive (" << e.r << ", " << e.g << ", " << e.b << ")"
            << ", normal scale " << material.normalScale << ", occlusion strength " << material.occlusionStrength
            << ", " << alphaModeName(material.alphaMode);
        if (material.alphaMode == AlphaMode::Mask) out << " at " << material.alphaCutoff;
        out << (material.doubleSided ? ", double-sided" : "") << (material.unlit ? ", unlit" : "");
        if (material.ior) out << ", ior " << *material.ior;
        if (const auto& s = material.specular)
            out << ", specular " << s->factor << " colour (" << s->color.r << ", " << s->color.g << ", "
                << s->color.b << ")";
        if (material.transmission) out << ", transmission " << *material.transmission;
        if (const auto& v = material.volume)
            out << ", volume thickness " << v->thickness << " attenuation (" << v->attenuationColor.r << ", "
                << v->attenuationColor.g << ", " << v->attenuationColor.b << ") over "
                << v->attenuationDistance;
        if (const auto& s = material.sheen)
            out << ", sheen (" << s->color.r << ", " << s->color.g << ", " << s->color.b << ") roughness "
                << s->roughness;
        if (const auto& c = material.clearcoat)
            out << ", clearcoat " << c->factor << " roughness " << c->roughness;
        out << "\n";
        for (const auto& line : material.notImplemented)
            out << "  " << line << "\n";
    }
    std::size_t blended = 0;
    for (std::size_t p = 0; p < scene.primitives.size(); ++p)
        if (analysis.keyOf(p).alphaMode == AlphaMode::Blend)
            ++blended;
    out << "pass 0: opaque and masked, " << plural(scene.primitives.size() - blended, "primitive")
        << ", depth written\n";
    if (analysis.needsBlendPass)
        out << "pass 1: blended, " << plural(blended, "primitive")
            << " sorted back to front, depth tested and not written: the scene has BLEND materials\n";
    for (std::size_t t = 0; t < scene.textures.size(); ++t)
        out << "texture " << t << " (image " << scene.textures[t].image
            << "): " << (analysis.texturesUsed[t] ? "loaded" : "not loaded, no drawn variant reads it")
            << "\n";
    std::size_t used = 0;
    for (std::size_t i = 0; i < scene.images.size(); ++i) {
        if (!analysis.imagesUsed[i]) continue;
        ++used;
        // An image only a light map reads is neither colour nor data of the material: say what it is.
        if (!analysis.imagesAsColor[i] && !analysis.imagesAsData[i]) {
            out << withoutFile(scene, scene.images[i].label)
                << ": decoded once, as a light map (MOZ_lightmap)\n";
            continue;
        }
        out << withoutFile(scene, scene.images[i].label) << ": decoded once, as "
            << (analysis.imagesAsColor[i] && analysis.imagesAsData[i] ? "sRGB colour and linear data"
                : analysis.imagesAsColor[i]                           ? "sRGB colour"
                                                                      : "linear data")
            << (analysis.imagesMipmapped[i] ? ", with its mip chain"
                                            : ", level 0 only: no sampler that reads it filters between mips");
        if (const Image& pixels = scene.images[i].pixels; !pixels.empty())
            out << "; " << pixels.width << " x " << pixels.height << ", " << pixels.channels << " channels";
        out << "\n";
    }
    out << plural(used, "image") << " of " << scene.images.size() << " decoded\n";
    return out.str();
}

} // namespace texgraph
