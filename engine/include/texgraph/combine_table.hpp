// The one definition of every combine function, used by all three of its consumers: the GLSL generator (fused
// multi-texture pass), the framebuffer lowering (blend state for multi-pass) and the double-precision CPU
// reference. Each TEXTURE_ENV_MODE is defined here too, as the COMBINE setting it equals for each base format
// (that is how the reference page's table reads), so env modes have no formulas of their own.
#pragma once

#include "texgraph/plan.hpp"
#include "texgraph/technique.hpp"

#include <array>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace texgraph {

// How the framebuffer (multi-pass) form expresses a function when argument `previousArgument` is PREVIOUS
// with a plain operand: the pass writes argument `outputArgument` and blending computes
//   output * src (op) framebuffer * dst.
// Factors are given for the RGB channel; for the alpha channel *_COLOR reads as *_ALPHA.
struct BlendPattern {
    int previousArgument;
    int outputArgument;
    BlendFactor src;
    BlendFactor dst;
    BlendOp op;
    int weightArgument = -1;      // INTERPOLATE: the argument written to the source alpha, read by SRC_ALPHA
    int constantArgument = -1;    // this argument must be the stage's CONSTANT: it becomes the blend constant
    int scale = 1;                // the RGB_SCALE / ALPHA_SCALE it realizes
    bool staysInUnitRange = true; // false: results can leave [0,1], so only a clamping (UNORM) target works
};

// What a lit combine function (METALLIC_ROUGHNESS, ...) reads at a fragment besides its arguments: the
// frame's image-based lighting as seen from the fragment's shading normal and eye direction. The reference
// supplies it from the CPU images the device samples; the generated shaders look the same things up on the
// device.
class ImageLightingLookup {
public:
    virtual glm::dvec3 irradiance() const = 0;                  // E at the shading normal
    virtual glm::dvec3 prefiltered(double roughness) const = 0; // the cube at the reflected direction
    virtual glm::dvec2 albedo(double roughness) const = 0;      // the albedo table at (n.v, roughness)
    // The cube straight through the surface (the view direction's continuation), at level roughness x
    // (levels - 1): what a thin transmissive surface lets through.
    virtual glm::dvec3 transmitted(double roughness) const = 0;
    virtual double nDotV() const = 0; // as the albedo table reads it (imageLightingNDotV)
    virtual double exposure() const = 0;
    // What the frame's punctual lights add for this material (zero where the technique is not lit by them),
    // with the dielectric's F0 colour, specular weight and diffuse weight (punctualLightRadiance).
    virtual glm::dvec3 punctual(const glm::dvec3& baseColor, double metallic, double roughness,
                                const glm::dvec3& dielectricF0, double specularWeight,
                                double diffuseWeight) const = 0;
    // What they add through a sheen of this colour and roughness (KHR_materials_sheen).
    virtual glm::dvec3 punctualSheen(const glm::dvec3& color, double roughness) const = 0;

protected:
    ~ImageLightingLookup() = default;
};

struct CombineFunctionInfo {
    CombineFunction function;
    int arguments; // how many of Arg0..Arg2 it reads
    bool rgbOnly;  // DOT3: not an alpha function
    // GLSL over the arguments a0, a1, a2 (vec3 for RGB, float for alpha), before scale and clamp.
    std::string_view glsl;
    // The same in double precision: RGB arguments, or alpha in .x of each.
    glm::dvec3 (*evaluate)(const glm::dvec3& a0, const glm::dvec3& a1, const glm::dvec3& a2);
    // The framebuffer form, one pattern per way PREVIOUS can appear; none: the function needs an
    // intermediate.
    std::array<BlendPattern, 3> blendPatterns;
    int blendPatternCount;
    // How far an error of e in one argument (each channel) can move the result, before the scale: e for
    // every function but DOT3, whose 4 (a0 - 1/2) . (a1 - 1/2) moves by 4 x 3 x 1/2 e = 6 e. What a stored
    // (rounded) PREVIOUS costs a later stage (multiPassErrorBound255).
    double argumentGain = 1.0;
    // Lit functions read the frame's image lighting and the shading normal (`evaluate` is then null, and
    // `evaluateLit` the double-precision form).
    bool readsImageLighting = false;
    glm::dvec3 (*evaluateLit)(const glm::dvec3& a0, const glm::dvec3& a1, const glm::dvec3& a2,
                              const ImageLightingLookup& lighting) = nullptr;
};

const CombineFunctionInfo& combineFunctionInfo(CombineFunction function);

// The COMBINE setting an env mode equals for a base format; nullopt where the reference page says
// "undefined" (DECAL on ALPHA, LUMINANCE, LUMINANCE_ALPHA or INTENSITY textures).
std::optional<Combine> envModeAsCombine(EnvMode mode, BaseFormat format);

// The combine a stage actually performs: its COMBINE setting, or its env mode's equivalent. Throws
// texgraph::Error naming the stage for an undefined combination.
Combine effectiveCombine(const Stage& stage, int stageIndex);

// glBlendFunc's factors, for the blends a fused shader computes itself (FRAMEBUFFER passes folded into one
// pass) and for the reference: GLSL over vec4 `src`, `dst` and `constant`, and the same in double for one
// channel (0..3). The alpha channel of a *_COLOR factor is the alpha, as in GL.
struct BlendFactorInfo {
    BlendFactor factor;
    std::string_view glsl; // a vec4
    double (*evaluate)(const glm::dvec4& src, const glm::dvec4& dst, const glm::dvec4& constant, int channel);
};
const BlendFactorInfo& blendFactorInfo(BlendFactor factor);

// Operands, applied to a source's colour (RGB) or alpha; one definition for GLSL and the reference.
std::string_view operandGlsl(Operand operand, bool alphaChannel); // e.g. "(1.0 - {}.rgb)"
glm::dvec3 applyOperand(Operand operand, const glm::dvec4& source, bool alphaChannel);

} // namespace texgraph
