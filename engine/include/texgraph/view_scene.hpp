// A glTF 2.0 scene as the viewer draws it, as plain data: primitives in their own space with world
// matrices, metallic-roughness materials, textures with their samplers, decoded images and cameras, all in
// glTF's own frame (+y up, metres). Loading checks everything the file declares before anything is used
// (external URIs, buffer and accessor ranges, indices, NaN and infinite attributes, required extensions) and
// decodes only the images that the scene's materials use on meshes able to show them, each image once.
#pragma once

#include "texgraph/image.hpp"
#include "texgraph/image_lighting.hpp"
#include "texgraph/load_progress.hpp"
#include "texgraph/mesh.hpp"
#include "texgraph/sampler_desc.hpp"
#include "texgraph/view_animation.hpp"

#include <array>
#include <filesystem>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace texgraph {

enum class AlphaMode { Opaque, Mask, Blend };
std::string_view alphaModeName(AlphaMode mode); // "OPAQUE", "MASK", "BLEND" as glTF spells them

// The texture slots of a glTF material, in one order that the analysis, the shaders and --explain share.
// The textures a material reads: the core five, then those of KHR_materials_clearcoat (its factor in red, its
// roughness in green, its normal), _sheen (colour in RGB, roughness in alpha), _transmission (red) and
// _specular (the weight in alpha, the colour in RGB).
enum class MaterialSlot {
    BaseColor,
    MetallicRoughness,
    Normal,
    Occlusion,
    Emissive,
    Clearcoat,
    ClearcoatRoughness,
    ClearcoatNormal,
    SheenColor,
    SheenRoughness,
    Transmission,
    Specular,
    SpecularColor
};
inline constexpr int kMaterialSlotCount = 13;
std::string_view materialSlotName(MaterialSlot slot); // "baseColor", "metallicRoughness", ...
// Whether a slot holds colour (decoded from sRGB by the sampler) or data (read as stored).
ColorSpace materialSlotColorSpace(MaterialSlot slot);

struct MaterialTexture {
    int texture = -1; // index into ViewScene::textures; -1: none
    int texCoord = 0; // the TEXCOORD_n set, after KHR_texture_transform's texCoord override
    // KHR_texture_transform as the matrix T * R * S that maps a mesh coordinate to the one sampled.
    glm::mat3 transform{1.0f};
    bool transformed = false;
    bool present() const { return texture >= 0; }
};

struct ViewMaterial {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};
    float metallicFactor = 1.0f;
    float roughnessFactor = 1.0f;
    float normalScale = 1.0f;
    float occlusionStrength = 1.0f;
    glm::vec3 emissiveFactor{0.0f}; // already multiplied by KHR_materials_emissive_strength
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    bool unlit = false; // KHR_materials_unlit
    // KHR_materials_ior: the dielectric's index of refraction, which sets its F0 = ((ior - 1) / (ior + 1))^2
    // (glTF's default 1.5 gives 0.04). Absent: the default.
    std::optional<float> ior;
    // KHR_materials_clearcoat: a clear dielectric coat (F0 0.04) over the material, of this strength and
    // roughness (times their textures' red and green), at the coat's own normal (clearcoatNormalTexture, or
    // the surface's unbumped normal).
    struct Clearcoat {
        float factor = 0.0f, roughness = 0.0f, normalScale = 1.0f;
    };
    std::optional<Clearcoat> clearcoat;
    // KHR_materials_sheen: a sheen (the Charlie distribution) of this colour and roughness over the base.
    struct Sheen {
        glm::vec3 color{0.0f};
        float roughness = 0.0f;
    };
    std::optional<Sheen> sheen;
    // KHR_materials_transmission: the fraction of the diffuse lobe's light that passes through the surface
    // (times the texture's red); texgraph treats the surface as thin-walled.
    std::optional<float> transmission;
    // KHR_materials_specular: the dielectric's specular weight (F90) and the colour its F0 is multiplied by.
    struct Specular {
        float factor = 1.0f;
        glm::vec3 color{1.0f};
    };
    std::optional<Specular> specular;
    // KHR_materials_volume: the light the thickness absorbs, attenuationColor^(thickness /
    // attenuationDistance) on the transmitted light (0 distance: none absorbed).
    struct Volume {
        float thickness = 0.0f;
        float attenuationDistance = 0.0f; // 0: infinite
        glm::vec3 attenuationColor{1.0f};
    };
    std::optional<Volume> volume;
    std::array<MaterialTexture, kMaterialSlotCount> textures{};
    // MOZ_lightmap (Mozilla's light-map extension, as texgraph-bake writes it): the light map's texture and
    // set, and the scale of its texels. A texel times the intensity is the irradiance E the surface receives
    // (the convention of three.js's light maps): a Lambertian surface shows base colour x E / pi.
    MaterialTexture lightmap;
    float lightmapIntensity = 1.0f;
    // What the viewer leaves out of this material, one line each: "KHR_materials_clearcoat is not
    // implemented: clearcoatTexture, clearcoatRoughnessTexture not loaded" (for --explain).
    std::vector<std::string> notImplemented;
    const MaterialTexture& slot(MaterialSlot s) const { return textures[static_cast<std::size_t>(s)]; }
};

struct ViewTexture {
    int image = -1;
    SamplerDesc sampler; // the glTF sampler's wrap and filters; the default sampler (repeat, trilinear)
};

struct ViewImage {
    std::string label; // "BoxTextured.gltf: image 0 (CesiumLogoFlat.png)"
    Image pixels;      // empty unless a used texture reads it
};

struct ViewPrimitive {
    std::string name; // "BoxTextured.gltf: mesh 0 primitive 0 (node 1)"
    MeshData mesh;    // in the primitive's own space; triangles counter-clockwise in world space
    glm::mat4 world{1.0f};
    int material = -1; // -1: glTF's default material
    // Which attributes the file supplied (the mesh holds defaults or generated values for the others: flat
    // normals where NORMAL is missing, tangents from TEXCOORD_0 where TANGENT is).
    bool hasNormals = false, hasTangents = false, hasColors = false;
    int texCoordSets = 0; // TEXCOORD_0 .. TEXCOORD_{n-1} present (the mesh keeps the first two)
    bool tangentsGenerated = false;
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f}; // world space
    int node = -1;                              // the node that draws it (-1: a document without nodes)
    // Where it is skinned or morphed, what posing reads (the mesh above is then the current pose); null
    // for a rigid primitive, which a pose only moves (`world`).
    std::shared_ptr<const PrimitiveDeformation> deformation;
    // KHR_materials_variants: per variant of the scene, the material it draws with (-1: glTF's default
    // material); empty when the primitive maps none. `fileMaterial` is what it draws without a variant.
    std::vector<int> variantMaterials;
    int fileMaterial = -1;
};

struct ViewCamera {
    std::string name;
    bool orthographic = false;
    float yfovRadians = 0.8f;
    float aspectRatio = 0.0f; // 0: the target's
    float xmag = 1.0f, ymag = 1.0f;
    float znear = 0.01f;
    float zfar = 0.0f;     // 0: infinite (perspective only)
    glm::mat4 world{1.0f}; // the camera looks down its -z, +y up
    int node = -1;         // the node it hangs from (a pose moves it)
};

// A KHR_lights_punctual light of the scene: the light as the shading takes it (world space, under the
// current pose) and the node it hangs from.
struct ViewLight {
    std::string name;
    PunctualLight light;
    int node = -1;
};

struct ViewScene {
    std::filesystem::path path;
    std::vector<ViewPrimitive> primitives;
    std::vector<ViewMaterial> materials;
    std::vector<ViewTexture> textures;
    std::vector<ViewImage> images;
    std::vector<ViewCamera> cameras;
    std::vector<ViewLight> lights;     // in scene order
    std::vector<std::string> warnings; // unknown optional extensions, skipped primitives, TinyGLTF's notes
    std::vector<std::string> extensionsUsed, extensionsRequired; // as the file lists them
    // KHR_materials_variants: the variants' names, and the one the primitives' materials are of (-1: none).
    std::vector<std::string> materialVariants;
    int materialVariant = -1;
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
    int decodedImages = 0; // how many images were decoded (each at most once)
    // What moves (view_animation.hpp): every node of the file, parents before children in `nodeOrder`.
    std::vector<ViewNode> nodes;
    std::vector<int> nodeOrder;
    std::vector<ViewSkin> skins;
    std::vector<ViewAnimation> animations;

    // The latest key time of any animation (0: none).
    float animationEnd() const;

    // The material a primitive is drawn with: its own, or glTF's default material.
    const ViewMaterial& materialOf(const ViewPrimitive& primitive) const;
    // `primitives` (indices) sorted from the farthest to the nearest under `view`, by the view-space depth of
    // each one's bounds centre; ties keep their order. How both glTF renderers order blended primitives.
    void sortBackToFront(std::vector<int>& primitives, const glm::mat4& view) const;
};

// The extensions the viewer implements, and what it does with each (--explain says so); a file that
// requires any other is refused.
struct GltfExtensionSupport {
    std::string_view name, use;
};
inline constexpr GltfExtensionSupport kSupportedGltfExtensions[] = {
    {"KHR_texture_transform",
     "each texture's offset, rotation and scale as its stage's matrix, and its texCoord"},
    {"KHR_materials_emissive_strength", "multiplies the emissive factor"},
    {"KHR_materials_unlit", "the base colour alone, at the exposure"},
    {"KHR_materials_ior", "the dielectric's F0 from its index of refraction, ((ior - 1) / (ior + 1))^2"},
    {"KHR_materials_specular", "the dielectric's F0 times specularColor and its Fresnel weighted by specular "
                               "(SPECULAR_METALLIC_ROUGHNESS)"},
    {"KHR_materials_clearcoat", "a clear coat (F0 0.04) over the material: a CLEARCOAT stage"},
    {"KHR_materials_sheen", "a sheen over the base (three.js's Charlie fits): a SHEEN stage"},
    {"KHR_materials_transmission", "thin-walled: the diffuse lobe lit by the environment through the surface "
                                   "(an extra pass, INTERPOLATEd in)"},
    {"KHR_materials_volume", "the attenuation colour over thicknessFactor on the transmitted light; "
                             "no refraction (thin-walled)"},
    {"MOZ_lightmap", "the light map as stages: base colour x E / pi in place of the environment's light"},
    {"KHR_mesh_quantization",
     "integer and normalized attributes and keyframes decoded as the extension defines"},
    {"KHR_draco_mesh_compression", "compressed primitives decoded with Draco when the file is read"},
    {"EXT_meshopt_compression", "compressed buffer views decoded with meshoptimizer when the file is read"},
    {"KHR_lights_punctual", "point, spot and directional lights added to the pbr shading, with the "
                            "extension's range and cone falloff"},
    {"EXT_texture_webp", "WebP images decoded by OpenImageIO, taken over the fallback image"},
    {"KHR_materials_variants",
     "--variant NAME draws a variant's materials (V steps through them in the window)"},
};
// The entry of `name`, or nullptr where the viewer does not implement it.
const GltfExtensionSupport* gltfExtensionSupport(std::string_view name);

// Which animations a pose plays: all of them (as the glTF Sample Viewer does), none (the rest pose), or one.
inline constexpr int kAllAnimations = -1;
inline constexpr int kNoAnimation = -2;

// Poses the scene at `seconds` of `animation` (an index, kAllAnimations or kNoAnimation): each node's rest
// transform overridden by the animated channels, sampled at that time (clamped to each sampler's keys),
// world matrices of nodes, primitives and cameras, skinned and morphed meshes (skinning as glTF's joint
// matrices world(joint) x inverseBind; a skinned primitive's own node transform is not applied, as the
// specification says), and bounds. Loading poses the rest.
void poseViewScene(ViewScene& scene, double seconds, int animation = kAllAnimations);

struct ViewLoadOptions {
    // KHR_materials_variants: the variant drawn, by name or index (empty: the file's own materials).
    std::string materialVariant;
    // Decode the images of every variant's materials, not only of those drawn (a viewer that switches).
    bool everyVariant = false;
};

// Reads a .gltf or .glb. Throws texgraph::Error naming the file and what is wrong in it (the JSON path
// where it is known, e.g. "materials[2].normalTexture.index: texture 9 does not exist"). `progress` hears
// of each image decoded.
ViewScene loadViewScene(const std::filesystem::path& path, const LoadProgressCallback& progress = {},
                        const ViewLoadOptions& options = {});

// Draws every primitive with its material of `variant` (an index into materialVariants, -1: the file's own
// materials); a primitive that maps no material to it keeps its own.
void selectMaterialVariant(ViewScene& scene, int variant);

} // namespace texgraph
