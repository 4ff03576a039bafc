#include "texgraph/combine_table.hpp"

#include "texgraph/error.hpp"
#include "texgraph/image_lighting.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/constants.hpp>

namespace texgraph {
namespace {

using V = glm::dvec3;

using BF = BlendFactor;
constexpr BlendPattern kNoPattern{0, 0, BF::One, BF::Zero, BlendOp::Add};

// SPECULAR_ and TRANSMITTED_METALLIC_ROUGHNESS: surface = (specular weight, roughness, metallic), each
// kept in [0, 1] as the shaders keep them; the diffuse lobe lit by E / pi, or by what the environment sends
// straight through the surface (the punctual lights' diffuse lobe then passes through as well).
glm::dvec3 litSurface(const V& base, const V& surface, const V& dielectricF0, bool transmitted,
                      const ImageLightingLookup& lighting) {
    const V s = glm::clamp(surface, 0.0, 1.0);
    const V f0 = glm::clamp(dielectricF0, 0.0, 1.0);
    const double weight = s.r, roughness = s.g, metallic = s.b;
    const V irradiance = lighting.irradiance();
    const V diffuseRadiance = transmitted ? lighting.transmitted(roughness) : irradiance / glm::pi<double>();
    return (surfaceRadiance(base, metallic, f0, weight, irradiance, diffuseRadiance,
                            lighting.prefiltered(roughness), lighting.albedo(roughness)) +
            lighting.punctual(base, metallic, roughness, f0, weight, transmitted ? 0.0 : 1.0)) *
           lighting.exposure();
}

// ARB_texture_env_combine and ARB_texture_env_dot3, as written in the reference page, each with the blend
// state that computes it in the framebuffer where one exists.
constexpr std::array<CombineFunctionInfo, 13> kCombineFunctions{{
    {CombineFunction::Replace,
     1,
     false,
     "a0",
     [](const V& a0, const V&, const V&) { return a0; },
     // REPLACE(PREVIOUS) leaves the framebuffer as it is.
     {{{0, 0, BF::Zero, BF::One, BlendOp::Add}, kNoPattern, kNoPattern}},
     1},
    {CombineFunction::Modulate,
     2,
     false,
     "a0 * a1",
     [](const V& a0, const V& a1, const V&) { return a0 * a1; },
     {{{1, 0, BF::DstColor, BF::Zero, BlendOp::Add},
       {0, 1, BF::DstColor, BF::Zero, BlendOp::Add},
       // "Modulate 2x": s*d + d*s. Results reach 2, so only a clamping target can hold them.
       {1, 0, BF::DstColor, BF::SrcColor, BlendOp::Add, -1, -1, 2, false}}},
     3},
    {CombineFunction::Add,
     2,
     false,
     "a0 + a1",
     [](const V& a0, const V& a1, const V&) { return a0 + a1; },
     {{{1, 0, BF::One, BF::One, BlendOp::Add, -1, -1, 1, false},
       {0, 1, BF::One, BF::One, BlendOp::Add, -1, -1, 1, false},
       kNoPattern}},
     2},
    {CombineFunction::AddSigned,
     2,
     false,
     "a0 + a1 - 0.5",
     [](const V& a0, const V& a1, const V&) { return a0 + a1 - 0.5; },
     {kNoPattern, kNoPattern, kNoPattern},
     0},
    {CombineFunction::Interpolate,
     3,
     false,
     "a0 * a2 + a1 * (1.0 - a2)",
     [](const V& a0, const V& a1, const V& a2) { return a0 * a2 + a1 * (1.0 - a2); },
     {{// DECAL: a0 * w + PREVIOUS * (1 - w), the weight in the source alpha.
       {1, 0, BF::SrcAlpha, BF::OneMinusSrcAlpha, BlendOp::Add, 2},
       {0, 1, BF::OneMinusSrcAlpha, BF::SrcAlpha, BlendOp::Add, 2},
       // BLEND: CONSTANT * s + PREVIOUS * (1 - s), the constant as the blend constant.
       {1, 2, BF::ConstantColor, BF::OneMinusSrcColor, BlendOp::Add, -1, 0}}},
     3},
    {CombineFunction::Subtract,
     2,
     false,
     "a0 - a1",
     [](const V& a0, const V& a1, const V&) { return a0 - a1; },
     {{{1, 0, BF::One, BF::One, BlendOp::Subtract, -1, -1, 1, false},
       {0, 1, BF::One, BF::One, BlendOp::ReverseSubtract, -1, -1, 1, false},
       kNoPattern}},
     2},
    {CombineFunction::Dot3Rgb,
     2,
     true,
     "vec3(4.0 * dot(a0 - 0.5, a1 - 0.5))",
     [](const V& a0, const V& a1, const V&) { return V(4.0 * glm::dot(a0 - 0.5, a1 - 0.5)); },
     {kNoPattern, kNoPattern, kNoPattern},
     0,
     6.0},
    {CombineFunction::Dot3Rgba,
     2,
     true,
     "vec3(4.0 * dot(a0 - 0.5, a1 - 0.5))",
     [](const V& a0, const V& a1, const V&) { return V(4.0 * glm::dot(a0 - 0.5, a1 - 0.5)); },
     {kNoPattern, kNoPattern, kNoPattern},
     0,
     6.0},
    // The glTF material's lit colour (image_lighting.glsl, image_lighting.hpp). Not affine in the base
    // colour (metals take F0 from it), so no blend state computes it: a multi-pass form reads PREVIOUS from
    // an intermediate. Its gain is the light reaching the surface, which the frame decides: 1 stands for a
    // result that stays in [0, 1] without clamping (exposure and environment of at most unit radiance).
    {CombineFunction::MetallicRoughness,
     3,
     true,
     "litMetallicRoughness(a0, a1, a2)",
     nullptr,
     {kNoPattern, kNoPattern, kNoPattern},
     0,
     1.0,
     true,
     [](const V& base, const V& values, const V& factors, const ImageLightingLookup& lighting) {
         const double roughness = std::clamp(values.g * factors.g, 0.0, 1.0);
         const double metallic = std::clamp(values.b * factors.b, 0.0, 1.0);
         const double inverseIor = factors.r; // 1 / KHR_materials_ior's ior (0: glTF's default 1.5)
         return (metallicRoughnessRadiance(base, metallic, lighting.irradiance(),
                                           lighting.prefiltered(roughness), lighting.albedo(roughness),
                                           inverseIor) +
                 lighting.punctual(base, metallic, roughness, V(dielectricF0(inverseIor)), 1.0, 1.0)) *
                lighting.exposure();
     }},
    // The material extensions' lit functions (technique.hpp), each affine in nothing the blend state can
    // use: like METALLIC_ROUGHNESS, they read PREVIOUS from an intermediate in a multi-pass form.
    {CombineFunction::SpecularMetallicRoughness,
     3,
     true,
     "litSpecularMetallicRoughness(a0, a1, a2)",
     nullptr,
     {kNoPattern, kNoPattern, kNoPattern},
     0,
     1.0,
     true,
     [](const V& base, const V& surface, const V& f0, const ImageLightingLookup& lighting) {
         return litSurface(base, surface, f0, false, lighting);
     }},
    {CombineFunction::TransmittedMetallicRoughness,
     3,
     true,
     "litTransmittedMetallicRoughness(a0, a1, a2)",
     nullptr,
     {kNoPattern, kNoPattern, kNoPattern},
     0,
     1.0,
     true,
     [](const V& base, const V& surface, const V& f0, const ImageLightingLookup& lighting) {
         return litSurface(base, surface, f0, true, lighting);
     }},
    {CombineFunction::Sheen,
     3,
     true,
     "litSheen(a0, a1, a2)",
     nullptr,
     {kNoPattern, kNoPattern, kNoPattern},
     0,
     1.0,
     true,
     [](const V& below, const V& color, const V& roughness, const ImageLightingLookup& lighting) {
         const V sheen = lighting.irradiance() * color * sheenEnvironmentBrdf(lighting.nDotV(), roughness.r) +
                         lighting.punctualSheen(color, roughness.r);
         return below * sheenAlbedoScaling(color) + sheen * lighting.exposure();
     }},
    {CombineFunction::Clearcoat,
     3,
     true,
     "litClearcoat(a0, a1, a2)",
     nullptr,
     {kNoPattern, kNoPattern, kNoPattern},
     0,
     1.0,
     true,
     [](const V& below, const V& coat, const V&, const ImageLightingLookup& lighting) {
         // The reference lights every fragment at its surface normal (it models no bump), so the coat's
         // surface and shading normals (coat.b 0 or 1) are the same normal there; its own normal map (1/2)
         // would bump it, which the reference does not model.
         if (coat.b > 0.25 && coat.b <= 0.75)
             throw Error("reference: CLEARCOAT at a normal map of the coat's own is not modelled (the "
                         "reference models no bump)");
         const double strength = coat.r;
         const double roughness = clearcoatRoughness(coat.g);
         const glm::dvec2 albedo = lighting.albedo(roughness);
         const V radiance = lighting.prefiltered(roughness) * (kClearcoatF0 * albedo.x + albedo.y) +
                            lighting.punctual(V(0.0), 0.0, roughness, V(kClearcoatF0), 1.0, 0.0);
         const double fresnel = kClearcoatF0 + (1.0 - kClearcoatF0) * std::pow(1.0 - lighting.nDotV(), 5.0);
         return below * (1.0 - strength * fresnel) + strength * radiance * lighting.exposure();
     }},
}};

using D = glm::dvec4;
constexpr std::array<BlendFactorInfo, 12> kBlendFactors{{
    {BF::Zero, "vec4(0.0)", [](const D&, const D&, const D&, int) { return 0.0; }},
    {BF::One, "vec4(1.0)", [](const D&, const D&, const D&, int) { return 1.0; }},
    {BF::SrcColor, "src", [](const D& s, const D&, const D&, int c) { return s[c]; }},
    {BF::OneMinusSrcColor, "(1.0 - src)", [](const D& s, const D&, const D&, int c) { return 1.0 - s[c]; }},
    {BF::DstColor, "dst", [](const D&, const D& d, const D&, int c) { return d[c]; }},
    {BF::OneMinusDstColor, "(1.0 - dst)", [](const D&, const D& d, const D&, int c) { return 1.0 - d[c]; }},
    {BF::SrcAlpha, "vec4(src.a)", [](const D& s, const D&, const D&, int) { return s.a; }},
    {BF::OneMinusSrcAlpha, "vec4(1.0 - src.a)",
     [](const D& s, const D&, const D&, int) { return 1.0 - s.a; }},
    {BF::DstAlpha, "vec4(dst.a)", [](const D&, const D& d, const D&, int) { return d.a; }},
    {BF::OneMinusDstAlpha, "vec4(1.0 - dst.a)",
     [](const D&, const D& d, const D&, int) { return 1.0 - d.a; }},
    {BF::ConstantColor, "constant", [](const D&, const D&, const D& k, int c) { return k[c]; }},
    {BF::OneMinusConstantColor, "(1.0 - constant)",
     [](const D&, const D&, const D& k, int c) { return 1.0 - k[c]; }},
}};

constexpr CombineSource kTexture{SourceKind::Texture};
constexpr CombineSource kPrevious{SourceKind::Previous};
constexpr CombineSource kConstant{SourceKind::Constant};

CombineChannel channel(CombineFunction function, CombineSource a0, CombineSource a1 = kPrevious,
                       CombineSource a2 = kConstant, Operand o0 = Operand::SrcColor,
                       Operand o1 = Operand::SrcColor, Operand o2 = Operand::SrcAlpha) {
    return CombineChannel{.function = function, .sources = {a0, a1, a2}, .operands = {o0, o1, o2}};
}

// Alpha channels take alpha operands only.
CombineChannel alphaChannel(CombineFunction function, CombineSource a0, CombineSource a1 = kPrevious,
                            CombineSource a2 = kConstant) {
    return channel(function, a0, a1, a2, Operand::SrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha);
}

bool hasAlpha(BaseFormat format) {
    return format == BaseFormat::Rgba || format == BaseFormat::LuminanceAlpha ||
           format == BaseFormat::Alpha || format == BaseFormat::Intensity;
}

bool hasColor(BaseFormat format) {
    return format != BaseFormat::Alpha;
}

} // namespace

const CombineFunctionInfo& combineFunctionInfo(CombineFunction function) {
    for (const auto& info : kCombineFunctions)
        if (info.function == function) return info;
    throw Error("unknown combine function");
}

const BlendFactorInfo& blendFactorInfo(BlendFactor factor) {
    for (const auto& info : kBlendFactors)
        if (info.factor == factor) return info;
    throw Error("unknown blend factor");
}

std::optional<Combine> envModeAsCombine(EnvMode mode, BaseFormat format) {
    using F = CombineFunction;
    const auto keepPreviousColor = channel(F::Replace, kPrevious);
    const auto keepPreviousAlpha = alphaChannel(F::Replace, kPrevious);
    const auto modulateAlpha = alphaChannel(F::Modulate, kTexture, kPrevious);
    // The rows of the reference page's GL_TEXTURE_ENV_MODE table; LUMINANCE behaves as RGB and
    // LUMINANCE_ALPHA as RGBA, which the predicates above already express, except in DECAL.
    switch (mode) {
    case EnvMode::Replace:
        return Combine{.rgb = hasColor(format) ? channel(F::Replace, kTexture) : keepPreviousColor,
                       .alpha = hasAlpha(format) ? alphaChannel(F::Replace, kTexture) : keepPreviousAlpha};
    case EnvMode::Modulate:
        return Combine{.rgb =
                           hasColor(format) ? channel(F::Modulate, kTexture, kPrevious) : keepPreviousColor,
                       .alpha = hasAlpha(format) ? modulateAlpha : keepPreviousAlpha};
    case EnvMode::Decal:
        // The specification's table of texture functions defines DECAL for RGB and RGBA textures only; it
        // is undefined for ALPHA, LUMINANCE, LUMINANCE_ALPHA and INTENSITY (Mesa passes the previous colour
        // through; other drivers need not), so a technique must say what it means with COMBINE.
        if (format != BaseFormat::Rgb && format != BaseFormat::Rgba) return std::nullopt;
        // Cv = Cp(1 - As) + Cs As: INTERPOLATE(Cs, Cp, As); without alpha As = 1, so Cv = Cs.
        return Combine{.rgb = hasAlpha(format) ? channel(F::Interpolate, kTexture, kPrevious, kTexture)
                                               : channel(F::Replace, kTexture),
                       .alpha = keepPreviousAlpha};
    case EnvMode::Blend:
        if (!hasColor(format)) return Combine{.rgb = keepPreviousColor, .alpha = modulateAlpha};
        // Cv = Cp(1 - Cs) + Cc Cs: INTERPOLATE(Cc, Cp, Cs).
        return Combine{.rgb = channel(F::Interpolate, kConstant, kPrevious, kTexture, Operand::SrcColor,
                                      Operand::SrcColor, Operand::SrcColor),
                       .alpha = format == BaseFormat::Intensity
                                    ? alphaChannel(F::Interpolate, kConstant, kPrevious, kTexture)
                                    : (hasAlpha(format) ? modulateAlpha : keepPreviousAlpha)};
    case EnvMode::Add:
        if (!hasColor(format)) return Combine{.rgb = keepPreviousColor, .alpha = modulateAlpha};
        return Combine{.rgb = channel(F::Add, kTexture, kPrevious),
                       .alpha = format == BaseFormat::Intensity
                                    ? alphaChannel(F::Add, kTexture, kPrevious)
                                    : (hasAlpha(format) ? modulateAlpha : keepPreviousAlpha)};
    case EnvMode::Combine:
        return std::nullopt; // not an env-mode equivalent: the stage's own setting applies
    }
    return std::nullopt;
}

Combine effectiveCombine(const Stage& stage, int stageIndex) {
    if (stage.mode == EnvMode::Combine) return stage.combine;
    const auto combine = envModeAsCombine(stage.mode, stage.texture.baseFormat);
    if (!combine)
        throw Error("stages[" + std::to_string(stageIndex) +
                    "]: " + std::string(stage.mode == EnvMode::Decal ? "DECAL" : "this mode") + " on a " +
                    std::string(baseFormatInfo(stage.texture.baseFormat).name) +
                    " texture is undefined in OpenGL; use COMBINE to say what is meant");
    return *combine;
}

std::string_view operandGlsl(Operand operand, bool alphaChannel) {
    // {} stands for the source's vec4 expression.
    switch (operand) {
    case Operand::SrcColor:
        return alphaChannel ? "{}.a" : "{}.rgb";
    case Operand::OneMinusSrcColor:
        return alphaChannel ? "(1.0 - {}.a)" : "(1.0 - {}.rgb)";
    case Operand::SrcAlpha:
        return alphaChannel ? "{}.a" : "vec3({}.a)";
    case Operand::OneMinusSrcAlpha:
        return alphaChannel ? "(1.0 - {}.a)" : "vec3(1.0 - {}.a)";
    }
    return "{}";
}

glm::dvec3 applyOperand(Operand operand, const glm::dvec4& source, bool alphaChannel) {
    switch (operand) {
    case Operand::SrcColor:
        return alphaChannel ? glm::dvec3(source.a) : glm::dvec3(source);
    case Operand::OneMinusSrcColor:
        return alphaChannel ? glm::dvec3(1.0 - source.a) : 1.0 - glm::dvec3(source);
    case Operand::SrcAlpha:
        return glm::dvec3(source.a);
    case Operand::OneMinusSrcAlpha:
        return glm::dvec3(1.0 - source.a);
    }
    return glm::dvec3(0.0);
}

} // namespace texgraph
