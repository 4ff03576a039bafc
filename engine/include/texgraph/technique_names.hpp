// The spellings of technique.hpp's enumerations, the single table used by technique JSON, the plan printer
// and command lines. They are OpenGL's names without the GL_ prefix (glTexEnv, ARB_texture_env_combine,
// glTexGen, glAlphaFunc, glBlendFunc); colour spaces are lower case ("srgb", "linear").
//
// Each enumeration has the same three functions, as for the sampler enums in sampler_desc.hpp:
//   xxxName(value)    the spelling; "?" for a value outside the enumeration
//   xxxFromName(text) the value, or nullopt for an unknown name (names match exactly, case included)
//   allXxx()          every value in declaration order, for listing the allowed names in messages
#pragma once

#include "texgraph/technique.hpp"

#include <optional>
#include <span>
#include <string_view>

namespace texgraph {

// TEXTURE0 .. TEXTURE31: the texture units a combine source can name (GL 1.4's crossbar).
inline constexpr int kMaxTextureUnits = 32;

// "UV0", "UV1", "OBJECT_LINEAR", "EYE_LINEAR", "SPHERE_MAP", "REFLECTION_MAP", "NORMAL_MAP"
std::string_view texCoordSourceName(TexCoordSource source);
std::optional<TexCoordSource> texCoordSourceFromName(std::string_view name);
std::span<const TexCoordSource> allTexCoordSources();

// "PER_VERTEX", "PER_PIXEL"
std::string_view evaluationName(Evaluation evaluation);
std::optional<Evaluation> evaluationFromName(std::string_view name);
std::span<const Evaluation> allEvaluations();

// "CHECKER", "BRICKS", "NOISE", "FOLIAGE"
std::string_view proceduralKindName(ProceduralKind kind);
std::optional<ProceduralKind> proceduralKindFromName(std::string_view name);
std::span<const ProceduralKind> allProceduralKinds();

// "REPLACE", "MODULATE", "DECAL", "BLEND", "ADD", "COMBINE"
std::string_view envModeName(EnvMode mode);
std::optional<EnvMode> envModeFromName(std::string_view name);
std::span<const EnvMode> allEnvModes();

// "REPLACE", "MODULATE", "ADD", "ADD_SIGNED", "INTERPOLATE", "SUBTRACT", "DOT3_RGB", "DOT3_RGBA"
std::string_view combineFunctionName(CombineFunction function);
std::optional<CombineFunction> combineFunctionFromName(std::string_view name);
std::span<const CombineFunction> allCombineFunctions();

// "TEXTURE", "TEXTURE0" .. "TEXTURE31" (SourceKind::TextureUnit with that unit), "CONSTANT", "PRIMARY_COLOR",
// "PREVIOUS". A unit outside [0, kMaxTextureUnits) has the name "?"; "TEXTURE07" is not a name.
std::string_view combineSourceName(CombineSource source);
std::optional<CombineSource> combineSourceFromName(std::string_view name);
std::span<const CombineSource> allCombineSources(); // TEXTURE, TEXTURE0 .. TEXTURE31, CONSTANT, ...

// "SRC_COLOR", "ONE_MINUS_SRC_COLOR", "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA"
std::string_view operandName(Operand operand);
std::optional<Operand> operandFromName(std::string_view name);
std::span<const Operand> allOperands();

// "VERTEX_COLOR", "MATERIAL", "LIGHTING_PER_VERTEX", "LIGHTING_PER_PIXEL", "DIFFUSE_PER_VERTEX",
// "DIFFUSE_PER_PIXEL", "SPECULAR_PER_VERTEX", "SPECULAR_PER_PIXEL"
std::string_view primaryColorName(PrimaryColor primary);
std::optional<PrimaryColor> primaryColorFromName(std::string_view name);
std::span<const PrimaryColor> allPrimaryColors();

// "NONE", "PRECOMPUTED", "FORWARD_DIFFERENCE", "CENTRAL_DIFFERENCE", "NORMAL_MAP"
std::string_view bumpVariantName(BumpVariant variant);
std::optional<BumpVariant> bumpVariantFromName(std::string_view name);
std::span<const BumpVariant> allBumpVariants();

// "RG8", "RG16F", "RG32F"
std::string_view bumpStorageName(BumpStorage storage);
std::optional<BumpStorage> bumpStorageFromName(std::string_view name);
std::span<const BumpStorage> allBumpStorages();

// "SAME_FRAGMENT", "CUBE_MAP", "FRAMEBUFFER"
std::string_view passTargetName(PassTarget target);
std::optional<PassTarget> passTargetFromName(std::string_view name);
std::span<const PassTarget> allPassTargets();

// "NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS"
std::string_view compareFunctionName(CompareFunction function);
std::optional<CompareFunction> compareFunctionFromName(std::string_view name);
std::span<const CompareFunction> allCompareFunctions();

// "ZERO", "ONE", "SRC_COLOR", "ONE_MINUS_SRC_COLOR", "DST_COLOR", "ONE_MINUS_DST_COLOR", "SRC_ALPHA",
// "ONE_MINUS_SRC_ALPHA", "DST_ALPHA", "ONE_MINUS_DST_ALPHA", "CONSTANT_COLOR", "ONE_MINUS_CONSTANT_COLOR"
std::string_view blendFactorName(BlendFactor factor);
std::optional<BlendFactor> blendFactorFromName(std::string_view name);
std::span<const BlendFactor> allBlendFactors();

// "OFF", "OBJECT_LINEAR", "EYE_LINEAR", "SPHERE_MAP", "REFLECTION_MAP", "NORMAL_MAP"
std::string_view texGenModeName(TexGenMode mode);
std::optional<TexGenMode> texGenModeFromName(std::string_view name);
std::span<const TexGenMode> allTexGenModes();

// "NONE", "BACK", "FRONT"
std::string_view cullModeName(CullMode mode);
std::optional<CullMode> cullModeFromName(std::string_view name);
std::span<const CullMode> allCullModes();
std::string_view valueRangeName(ValueRange range);
std::optional<ValueRange> valueRangeFromName(std::string_view name);
std::span<const ValueRange> allValueRanges();

// "srgb", "linear"
std::string_view colorSpaceName(ColorSpace colorSpace);
std::optional<ColorSpace> colorSpaceFromName(std::string_view name);
std::span<const ColorSpace> allColorSpaces();

} // namespace texgraph
