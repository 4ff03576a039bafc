// The double-precision CPU reference of a technique's per-fragment work: texture-coordinate generation and
// the texture matrix (glTexGen), the chain of combine stages (glTexEnv, ARB_texture_env_combine/dot3), the
// alpha test (glAlphaFunc), the lit primary colour and the final blend. Combine functions, operands and
// env-mode equivalents are evaluated through combine_table.hpp, the same table the GLSL generator and the
// framebuffer lowering use, so the reference checks the rendering and its own tests check the table.
// Texture values come from reference_sampling.hpp; where on a mesh a fragment lies, from
// reference_raster.hpp.
#pragma once

#include "texgraph/camera.hpp"
#include "texgraph/combine_table.hpp"
#include "texgraph/technique.hpp"

#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <vector>

namespace texgraph {

// One point of the surface, in the spaces texgen reads. For per-vertex evaluation call referenceTexCoord at
// each vertex and interpolate the results; for per-pixel evaluation, interpolate the vertex and call it once.
struct ReferenceVertex {
    glm::dvec4 objectPosition{0.0, 0.0, 0.0, 1.0};
    glm::dvec4 eyePosition{0.0, 0.0, 0.0, 1.0};
    glm::dvec3 eyeNormal{0.0, 0.0, 1.0}; // unit length
    glm::dvec2 uv0{0.0};
    glm::dvec2 uv1{0.0};
    glm::dvec2 uv2{0.0};
    glm::dvec2 uv3{0.0};
    glm::dmat3 eyeToWorld{1.0}; // the view's rotation undone: the ENV_ sources index in world space
};

// The (s, t, r, q) a stage's coordinate source gives at `vertex`, before the texture matrix:
//   UV0 .. UV3 (u, v, 0, 1) · OBJECT_LINEAR plane · object position · EYE_LINEAR (plane · M^-1) · eye
//   position, M = eyePlaneModelView · SPHERE_MAP (s, t, 0, 1) · REFLECTION_MAP (r, 1) · NORMAL_MAP (n, 1).
// SPHERE_MAP is NaN in the one direction r = (0, 0, -1) where m = 0 (the page: the whole rim is that
// direction). Throws texgraph::Error for EYE_LINEAR with a singular eyePlaneModelView.
glm::dvec4 referenceTexCoord(const TexCoordDesc& texCoord, const ReferenceVertex& vertex);

// The 2D coordinate a texture is sampled at: (M c).xy / (M c).w, the projective division by q.
glm::dvec2 applyTextureMatrix(const glm::mat4& textureMatrix, glm::dvec4 coord);

// The fragment colour after `stages`, each stage's combine (effectiveCombine) evaluated in double and clamped
// to [0, 1]. textureValues[i] is stage i's texture as the shader sees it (decoded, base format applied);
// TEXTUREn reads textureValues[n]. `quantizeBits` (8 for RGBA8) rounds every stage's result to that many
// bits, modelling a multi-pass render whose framebuffer stores each stage's result. Arguments a function does
// not read are not evaluated. Throws texgraph::Error naming the stage for an undefined env mode, a texture
// argument beyond textureValues, a DOT3 alpha function or a scale other than 1, 2 or 4. A lit function
// (METALLIC_ROUGHNESS) reads `lighting`, the frame's image lighting at the fragment; without it, an error.
// With UNBOUNDED values the colour results are only kept non-negative (Technique::valueRange).
glm::dvec4 referenceCombineChain(const std::vector<Stage>& stages, std::span<const glm::dvec4> textureValues,
                                 const glm::dvec4& primaryColor, std::optional<int> quantizeBits,
                                 const ImageLightingLookup* lighting = nullptr,
                                 ValueRange range = ValueRange::Unit);

// Whether `value` passes `function` against `reference` (glAlphaFunc's and glDepthFunc's comparisons).
bool referenceCompare(CompareFunction function, double value, double reference);

// Whether a fragment of `alpha` passes glAlphaFunc. Both values are clamped to [0, 1] and compared in 8-bit
// steps, as GL compares at the framebuffer's fixed-point alpha precision.
bool referenceAlphaTest(const AlphaTest& alphaTest, double alpha);

// The lit primary colour (shaders/include/technique_lighting.glsl): the material under one directional light
// plus ambient (Blinn-Phong, no highlight on the unlit side), clamped to [0, 1] as fixed-function lighting
// was. `worldNormal` need not be unit length: it is normalized here, as the shader normalizes the normal it
// interpolates. `eye` is the camera's world position. `terms` weighs the diffuse and specular terms
// (primaryColorInfo); the default is the whole lit colour.
glm::dvec4
referenceLitColor(const Material& material, const DirectionalLight& light, const glm::dvec3& eye,
                  const glm::dvec3& worldPosition, const glm::dvec3& worldNormal,
                  const PrimaryColorInfo& terms = primaryColorInfo(PrimaryColor::LightingPerPixel));
// The same under a technique's Light (directional or a point), reflecting `diffuseColor` as the diffuse and
// ambient colour (the material's, or the vertex colour with COLOR_MATERIAL), with the light's own
// diffuse and specular colours.
glm::dvec4 referenceLitColor(const Material& material, const Light& light, const glm::dvec3& eye,
                             const glm::dvec3& worldPosition, const glm::dvec3& worldNormal,
                             const PrimaryColorInfo& terms, const glm::dvec4& diffuseColor);

// The technique's final blend of `source` over `destination` (what the target holds), with the same factors
// for colour and alpha as the fused and present passes set them; unclamped, as a float target stores it.
// The constant-colour factors give 0: a technique has no blend constant of its own.
glm::dvec4 referenceBlend(const Blending& blending, const glm::dvec4& source, const glm::dvec4& destination);

} // namespace texgraph
