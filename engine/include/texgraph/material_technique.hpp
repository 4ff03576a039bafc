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
// KHR_texture_transform is each stage's texture matrix and its texCoord the stage's UV set; MASK is the alpha
// test GEQUAL alphaCutoff, BLEND blending (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) with depth writes off,
// doubleSided culling off with two-sided lighting; KHR_materials_unlit keeps the base colour, times the
// exposure. Only what the scene analysis keeps for the primitive is lowered (view_analysis.hpp).
#pragma once

#include "texgraph/technique.hpp"
#include "texgraph/view_analysis.hpp"
#include "texgraph/view_scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace texgraph {

// The name under which a scene's image is a SUPPLIED texture source: "image 3", and back.
std::string suppliedImageName(int image);
int suppliedImageIndex(const std::string& name); // throws texgraph::Error for a name not made so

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
    // The light map alone, on a white surface: texgraph-view's `lightmap` debug view.
    bool lightmapOnly = false;
    std::vector<MaterialOverride> overrides;
};

// Primitive `primitive`'s material as a technique.
MaterialTechnique materialTechnique(const ViewScene& scene, const ViewAnalysis& analysis, int primitive,
                                    const MaterialTechniqueOptions& options = {});

// The mesh a primitive's technique draws: its own, with COLOR_0 times the base colour factor (the
// technique's primary colour is the vertex colour alone) and the tangent frame as dPdu and dPdv (glTF's
// bitangent w (n x t) points up the image, towards smaller v; dPdv points the other way).
MeshData materialTechniqueMesh(const ViewScene& scene, const ViewAnalysis& analysis, int primitive);

// The rotation from glTF's world (+y up) to the environment map's frame (+z up): (x, y, z) -> (x, -z, y).
glm::mat3 environmentFromGltfWorld();

} // namespace texgraph
