// The scene analysis behind "models only what a scene requires": each primitive's shader variant is what its
// material asks for, intersected with what its mesh supplies (a normal map on a mesh without the texture
// coordinates it reads is dropped, vertex colours count only where the mesh has COLOR_0). Only these
// variants are compiled, and only the textures they read are decoded and uploaded. Every decision carries
// its reason, which `texgraph-view --explain` prints.
#pragma once

#include "texgraph/shader_compiler.hpp"
#include "texgraph/view_scene.hpp"

#include <compare>
#include <string>
#include <string_view>
#include <vector>

namespace texgraph {

// pbr: the glTF specification's metallic-roughness BRDF lit by the environment. classic: the lecture's
// techniques on the same material (Blinn-Phong, a gloss map from roughness, an environment reflection scaled
// by metallic, occlusion applied as a light map).
enum class ViewShading { Pbr, Classic };
std::string_view viewShadingName(ViewShading shading); // "pbr", "classic"

// What a primitive's material asks for and its mesh supplies: what its technique is lowered from
// (material_technique.hpp). Primitives with equal keys and materials get equal techniques.
struct ViewVariantKey {
    std::array<bool, kMaterialSlotCount> textures{}; // which slots are sampled
    bool secondTexCoord = false;                     // some slot reads TEXCOORD_1
    bool textureTransform = false;                   // some slot has KHR_texture_transform
    bool vertexColor = false;                        // COLOR_0 multiplies the base colour
    AlphaMode alphaMode = AlphaMode::Opaque;
    bool doubleSided = false; // back faces drawn, their normal flipped
    bool unlit = false;
    // The material's layers and lobes beyond metallic-roughness (pbr shading only): KHR_materials_clearcoat,
    // _sheen, _transmission, _specular.
    bool clearcoat = false, sheen = false, transmission = false, specular = false;
    ViewShading shading = ViewShading::Pbr;
    auto operator<=>(const ViewVariantKey&) const = default;

    bool has(MaterialSlot slot) const { return textures[static_cast<std::size_t>(slot)]; }
};

// "baseColor+normal+MASK+doubleSided", the name --explain and the tests use.
std::string viewVariantName(const ViewVariantKey& key);

struct ViewVariant {
    ViewVariantKey key;
    std::vector<int> primitives; // indices into ViewScene::primitives
};

struct ViewAnalysis {
    std::vector<ViewVariant> variants; // in order of first use
    std::vector<int> primitiveVariant; // per primitive, an index into variants
    std::vector<bool> texturesUsed;    // per ViewScene::textures
    std::vector<bool> imagesUsed;      // per ViewScene::images
    std::vector<bool> imagesAsColor;   // per image: some use reads it as sRGB colour
    std::vector<bool> imagesAsData;    // per image: some use reads it as linear data
    // Per image: some use samples it with a mip filter. The others read level 0 only, so no chain is made.
    std::vector<bool> imagesMipmapped;
    // Per primitive, why its variant differs from what its material alone would ask for ("normalTexture
    // dropped: it reads TEXCOORD_1, which the mesh does not have"; "tangents generated: the mesh has none").
    std::vector<std::vector<std::string>> notes;
    // Per primitive: its material's MOZ_lightmap can be applied (the mesh has the set it reads).
    std::vector<bool> lightmapped;
    // The passes of a frame: opaque and masked primitives first, then blended ones back to front.
    bool needsBlendPass = false;

    // The variant primitive `primitive` is drawn with.
    const ViewVariantKey& keyOf(std::size_t primitive) const {
        return variants[static_cast<std::size_t>(primitiveVariant[primitive])].key;
    }
};

// Works on the scene's structure only (no pixels), so that loading can decode just the images it names.
ViewAnalysis analyseViewScene(const ViewScene& scene, ViewShading shading);

// The text of --explain: every variant, the primitives that use it and why, the passes, the textures and
// images that are loaded and those that are not.
std::string explainViewAnalysis(const ViewScene& scene, const ViewAnalysis& analysis);

} // namespace texgraph
