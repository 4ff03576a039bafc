// A glTF material as a technique of the pass graph (technique.hpp), for the primitive it is drawn on: what
// texgraph-view draws, in any form and intermediate. The lowering, stage by stage:
//   primary     COLOR_0 (premultiplied by the base colour factor, materialTechniqueMesh) or the factor;
//   baseColor   MODULATE by the base colour texture (sRGB), alpha 1 for OPAQUE;
//   lit         METALLIC_ROUGHNESS of that colour with the metallic-roughness texture (or white) and the
//               factors: the BRDF under the frame's image lighting, at the normal texture's bumped normal
//               (the supplied-normal-map bump variant);
//   occlusion   MODULATE by the occlusion texture's red channel (strength below 1: by 1 + s (o - 1), an
//               extra pass that interpolates);
//   emissive    ADD the emissive texture times the factor (an extra pass), or the factor alone;
//   light map   (MOZ_lightmap, in place of lit) MODULATE by the light map on its set, scaled to E / pi.
// Classic shading lowers the same material to the lecture's techniques: the per-pixel diffuse term times the
// base colour, the environment reflection INTERPOLATEd in by metalness (an extra pass: the reflection times
// the base colour, metalness as its alpha), the occlusion texture as a light map, the specular term times a
// gloss map of 1 - roughness ADDed (an extra pass), and emission. The debug views lower to the one input
// they show, as a colour: the base colour, the shading normal (SURFACE_NORMAL, bumped), metalness or
// roughness (that channel of the texture times the factor), occlusion, emission, a UV set
// (SURFACE_TEXCOORD_n), or the light map on white.
// KHR_texture_transform is each stage's texture matrix and its texCoord the stage's UV set; MASK is the alpha
// test GEQUAL alphaCutoff, BLEND blending (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) with depth writes off,
// doubleSided culling off with two-sided lighting; KHR_materials_unlit keeps the base colour, times the
// exposure. Only what the scene analysis keeps for the primitive is lowered (view_analysis.hpp).
#pragma once

#include "texgraph/technique.hpp"
#include "texgraph/view_analysis.hpp"
#include "texgraph/view_frame.hpp"
#include "texgraph/view_scene.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace texgraph {

// A scene's image as a SUPPLIED texture source: the whole image, or one of its channels alone (what a
// debug view or a gloss map reads of the metallic-roughness texture: G roughness, B metalness) as the
// LUMINANCE of a one-channel image.
struct SuppliedImage {
    int image = 0;
    int channel = -1; // -1: every channel
    bool operator==(const SuppliedImage&) const = default;
};
// Its name ("image 3", "image 3 channel 1") and back; throws texgraph::Error for a name not made so.
std::string suppliedImageName(const SuppliedImage& image);
SuppliedImage suppliedImageOf(const std::string& name);

struct MaterialTechnique {
    Technique technique;
    std::filesystem::path baseDir; // the folder its file textures are read from (a technique file's)
    // What the lowering could not express, one line each (for --explain): "normalTexture reads TEXCOORD_1:
    // the bump stage reads TEXCOORD_0 only, so the normal is not bumped".
    std::vector<std::string> notes;
};

// A technique file applied to a material (texgraph-view --technique): it replaces the material's technique,
// or its stages and extra passes extend it (PREVIOUS is then the material's colour).
struct MaterialOverride {
    int material = -1; // index into ViewScene::materials
    Technique technique;
    std::filesystem::path baseDir; // where the file's textures are, relative paths resolved from there
    bool replace = true;
    std::string file; // for notes
};

struct MaterialTechniqueOptions {
    // Scales the colours a technique holds as values (unlit colours, emission, the light map); the lit
    // colour takes it from the frame (FrameImageLighting::exposure).
    float exposure = 1.0f;
    // MOZ_lightmap, where the analysis keeps it, as the lecture's light map: the base colour times the light
    // the surface receives, E / pi, in place of the image-based lighting (occlusion and emission stay).
    bool lightmaps = true;
    // The light map pre-lit (the lecture's third form): each light-mapped primitive's base colour x E / pi
    // baked once into a texture over the light map's UV set (prelightChain, by the renderer at load) and
    // drawn with that one texture; occlusion and emission stay stages.
    bool prelit = false;
    // KHR_lights_punctual: the scene's lights light the metallic-roughness BRDF as well (its techniques
    // then have LightModel::punctualLights, and the frame passes ViewScene::lights).
    bool punctualLights = true;
    // The shading (the metallic-roughness BRDF, or the lecture's techniques) or a debug view, which shows
    // one input of the material instead (view_frame.hpp). The debug views are opaque and keep MASK's test.
    ViewLook look;
    // Classic shading's environment reflection on metals: an ENVIRONMENT source, the same environment the
    // image lighting is made from. None: metals are drawn without one (a note says so).
    std::optional<TextureSource> reflection;
    std::vector<MaterialOverride> overrides;
    // What the scene is drawn over in its shaded looks: the clear colour, or `reflection` (the
    // environment) on a sphere around the eye (environmentBackground), sharp or blurred.
    enum class Background { Color, Environment, Blurred };
    Background background = Background::Color;
    // The environment turned about glTF's up (+y) by this many degrees, and its light scaled: what the
    // background and classic shading's reflection show (the image lighting takes both from the frame,
    // FrameImageLighting).
    float environmentYawDegrees = 0.0f;
    float environmentIntensity = 1.0f;
};

// The environment as a background: an ENV_CUBE stage indexed by the view direction (the reflected ray's
// reverse, on a sphere centred on the eye), blurred by reading its chain from a coarse level, turned by
// `yawDegrees` and scaled by `scale` (the exposure times the environment's intensity; at most 4); drawn
// first, without depth.
Technique environmentBackground(const TextureSource& environment, bool blurred, float yawDegrees = 0.0f,
                                float scale = 1.0f);

// The SUPPLIED source of primitive `primitive`'s pre-lit texture ("prelit 4": linear, with mips where the
// light map's sampler reads them).
TextureSource prelitSource(const ViewScene& scene, int primitive);
// What a light-mapped primitive's pre-lit texture is baked from: its base colour (factor, COLOR_0, texture)
// times E / pi, alpha 1 (the drawn technique takes alpha from the base colour on its own UV set). None where
// the primitive is not light-mapped or its material is unlit.
std::optional<Technique> prelightChain(const ViewScene& scene, const ViewAnalysis& analysis, int primitive);

// Primitive `primitive`'s material as a technique.
MaterialTechnique materialTechnique(const ViewScene& scene, const ViewAnalysis& analysis, int primitive,
                                    const MaterialTechniqueOptions& options = {});

// The mesh a primitive's technique draws: its own, with COLOR_0 times the base colour factor (the
// technique's primary colour is the vertex colour alone) and the tangent frame as dPdu and dPdv (glTF's
// bitangent w (n x t) points up the image, towards smaller v; dPdv points the other way).
MeshData materialTechniqueMesh(const ViewScene& scene, const ViewAnalysis& analysis, int primitive);

// The rotation from glTF's world (+y up) to the environment map's frame (+z up): (x, y, z) -> (x, -z, y).
glm::mat3 environmentFromGltfWorld();
// The same for an environment turned by `yawDegrees` about glTF's up (counter-clockwise seen from above): a
// world direction d looks up the map at environmentFromGltfWorld() R(-yaw) d.
glm::mat3 environmentFromWorld(float yawDegrees);

} // namespace texgraph
