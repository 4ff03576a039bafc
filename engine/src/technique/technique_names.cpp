// The name tables of technique.hpp's enumerations, in declaration order.
#include "texgraph/technique_names.hpp"

#include "util/enum_names.hpp"

namespace texgraph {
namespace {

constexpr EnumName<TexCoordSource> kTexCoordSourceNames[] = {
    {TexCoordSource::Uv0, "UV0"},
    {TexCoordSource::Uv1, "UV1"},
    {TexCoordSource::Uv2, "UV2"},
    {TexCoordSource::Uv3, "UV3"},
    {TexCoordSource::ObjectLinear, "OBJECT_LINEAR"},
    {TexCoordSource::EyeLinear, "EYE_LINEAR"},
    {TexCoordSource::SphereMap, "SPHERE_MAP"},
    {TexCoordSource::ReflectionMap, "REFLECTION_MAP"},
    {TexCoordSource::NormalMap, "NORMAL_MAP"},
    {TexCoordSource::EnvironmentCube, "ENV_CUBE"},
    {TexCoordSource::EnvironmentSphere, "ENV_SPHERE"},
    {TexCoordSource::EnvironmentLatLong, "ENV_LAT_LONG"},
    {TexCoordSource::EnvironmentParaboloidFront, "ENV_PARABOLOID_FRONT"},
    {TexCoordSource::EnvironmentParaboloidBack, "ENV_PARABOLOID_BACK"},
};
constexpr auto kTexCoordSources = valuesOf(kTexCoordSourceNames);

constexpr EnumName<Evaluation> kEvaluationNames[] = {
    {Evaluation::PerVertex, "PER_VERTEX"},
    {Evaluation::PerPixel, "PER_PIXEL"},
};
constexpr auto kEvaluations = valuesOf(kEvaluationNames);

constexpr EnumName<ProceduralKind> kProceduralKindNames[] = {
    {ProceduralKind::Checker, "CHECKER"},      {ProceduralKind::Bricks, "BRICKS"},
    {ProceduralKind::Noise, "NOISE"},          {ProceduralKind::Foliage, "FOLIAGE"},
    {ProceduralKind::SineBumps, "SINE_BUMPS"},
};
constexpr auto kProceduralKinds = valuesOf(kProceduralKindNames);

constexpr EnumName<EnvMode> kEnvModeNames[] = {
    {EnvMode::Replace, "REPLACE"}, {EnvMode::Modulate, "MODULATE"}, {EnvMode::Decal, "DECAL"},
    {EnvMode::Blend, "BLEND"},     {EnvMode::Add, "ADD"},           {EnvMode::Combine, "COMBINE"},
};
constexpr auto kEnvModes = valuesOf(kEnvModeNames);

constexpr EnumName<CombineFunction> kCombineFunctionNames[] = {
    {CombineFunction::Replace, "REPLACE"},
    {CombineFunction::Modulate, "MODULATE"},
    {CombineFunction::Add, "ADD"},
    {CombineFunction::AddSigned, "ADD_SIGNED"},
    {CombineFunction::Interpolate, "INTERPOLATE"},
    {CombineFunction::Subtract, "SUBTRACT"},
    {CombineFunction::Dot3Rgb, "DOT3_RGB"},
    {CombineFunction::Dot3Rgba, "DOT3_RGBA"},
    {CombineFunction::MetallicRoughness, "METALLIC_ROUGHNESS"},
    {CombineFunction::SpecularMetallicRoughness, "SPECULAR_METALLIC_ROUGHNESS"},
    {CombineFunction::TransmittedMetallicRoughness, "TRANSMITTED_METALLIC_ROUGHNESS"},
    {CombineFunction::Sheen, "SHEEN"},
    {CombineFunction::Clearcoat, "CLEARCOAT"},
};
constexpr auto kCombineFunctions = valuesOf(kCombineFunctionNames);

// The source kinds that are one name each; TextureUnit is one name per unit (kTextureUnitNames).
constexpr EnumName<SourceKind> kSingleSourceNames[] = {
    {SourceKind::Texture, "TEXTURE"},
    {SourceKind::Constant, "CONSTANT"},
    {SourceKind::PrimaryColor, "PRIMARY_COLOR"},
    {SourceKind::Previous, "PREVIOUS"},
};

// Written out rather than formatted, so that a lookup is exact ("TEXTURE07" and "TEXTURE+1" are not units).
constexpr std::string_view kTextureUnitNames[kMaxTextureUnits] = {
    "TEXTURE0",  "TEXTURE1",  "TEXTURE2",  "TEXTURE3",  "TEXTURE4",  "TEXTURE5",  "TEXTURE6",  "TEXTURE7",
    "TEXTURE8",  "TEXTURE9",  "TEXTURE10", "TEXTURE11", "TEXTURE12", "TEXTURE13", "TEXTURE14", "TEXTURE15",
    "TEXTURE16", "TEXTURE17", "TEXTURE18", "TEXTURE19", "TEXTURE20", "TEXTURE21", "TEXTURE22", "TEXTURE23",
    "TEXTURE24", "TEXTURE25", "TEXTURE26", "TEXTURE27", "TEXTURE28", "TEXTURE29", "TEXTURE30", "TEXTURE31",
};

// TEXTURE, TEXTURE0 .. TEXTURE31, then the other single-name kinds: the order of SourceKind.
constexpr std::array<CombineSource, 4 + kMaxTextureUnits> makeAllCombineSources() {
    std::array<CombineSource, 4 + kMaxTextureUnits> sources{};
    std::size_t next = 0;
    sources[next++] = CombineSource{SourceKind::Texture};
    for (int unit = 0; unit < kMaxTextureUnits; ++unit)
        sources[next++] = CombineSource{SourceKind::TextureUnit, unit};
    for (SourceKind kind : {SourceKind::Constant, SourceKind::PrimaryColor, SourceKind::Previous})
        sources[next++] = CombineSource{kind};
    return sources;
}
constexpr auto kCombineSources = makeAllCombineSources();

constexpr EnumName<Operand> kOperandNames[] = {
    {Operand::SrcColor, "SRC_COLOR"},
    {Operand::OneMinusSrcColor, "ONE_MINUS_SRC_COLOR"},
    {Operand::SrcAlpha, "SRC_ALPHA"},
    {Operand::OneMinusSrcAlpha, "ONE_MINUS_SRC_ALPHA"},
};
constexpr auto kOperands = valuesOf(kOperandNames);

constexpr EnumName<PrimaryColor> kPrimaryColorNames[] = {
    {PrimaryColor::VertexColor, "VERTEX_COLOR"},
    {PrimaryColor::Material, "MATERIAL"},
    {PrimaryColor::LightingPerVertex, "LIGHTING_PER_VERTEX"},
    {PrimaryColor::LightingPerPixel, "LIGHTING_PER_PIXEL"},
    {PrimaryColor::DiffusePerVertex, "DIFFUSE_PER_VERTEX"},
    {PrimaryColor::DiffusePerPixel, "DIFFUSE_PER_PIXEL"},
    {PrimaryColor::SpecularPerVertex, "SPECULAR_PER_VERTEX"},
    {PrimaryColor::SpecularPerPixel, "SPECULAR_PER_PIXEL"},
    {PrimaryColor::SurfaceNormal, "SURFACE_NORMAL"},
    {PrimaryColor::SurfacePosition, "SURFACE_POSITION"},
    {PrimaryColor::SurfaceTexCoord0, "SURFACE_TEXCOORD_0"},
    {PrimaryColor::SurfaceTexCoord1, "SURFACE_TEXCOORD_1"},
};
constexpr auto kPrimaryColors = valuesOf(kPrimaryColorNames);

constexpr EnumName<BumpVariant> kBumpVariantNames[] = {
    {BumpVariant::None, "NONE"},
    {BumpVariant::Precomputed, "PRECOMPUTED"},
    {BumpVariant::ForwardDifference, "FORWARD_DIFFERENCE"},
    {BumpVariant::CentralDifference, "CENTRAL_DIFFERENCE"},
    {BumpVariant::NormalMap, "NORMAL_MAP"},
    {BumpVariant::SuppliedNormalMap, "SUPPLIED_NORMAL_MAP"},
};
constexpr auto kBumpVariants = valuesOf(kBumpVariantNames);

constexpr EnumName<BumpStorage> kBumpStorageNames[] = {
    {BumpStorage::Rg8, "RG8"},
    {BumpStorage::Rg16F, "RG16F"},
    {BumpStorage::Rg32F, "RG32F"},
};
constexpr auto kBumpStorages = valuesOf(kBumpStorageNames);

constexpr EnumName<PassTarget> kPassTargetNames[] = {
    {PassTarget::SameFragment, "SAME_FRAGMENT"},
    {PassTarget::CubeMap, "CUBE_MAP"},
    {PassTarget::Framebuffer, "FRAMEBUFFER"},
};
constexpr auto kPassTargets = valuesOf(kPassTargetNames);

constexpr EnumName<TexGenMode> kTexGenModeNames[] = {
    {TexGenMode::Off, "OFF"},
    {TexGenMode::ObjectLinear, "OBJECT_LINEAR"},
    {TexGenMode::EyeLinear, "EYE_LINEAR"},
    {TexGenMode::SphereMap, "SPHERE_MAP"},
    {TexGenMode::ReflectionMap, "REFLECTION_MAP"},
    {TexGenMode::NormalMap, "NORMAL_MAP"},
};
constexpr auto kTexGenModes = valuesOf(kTexGenModeNames);

constexpr EnumName<CullMode> kCullModeNames[] = {
    {CullMode::None, "NONE"},
    {CullMode::Back, "BACK"},
    {CullMode::Front, "FRONT"},
};
constexpr auto kCullModes = valuesOf(kCullModeNames);
constexpr EnumName<ValueRange> kValueRangeNames[] = {
    {ValueRange::Unit, "UNIT"},
    {ValueRange::Unbounded, "UNBOUNDED"},
};
constexpr auto kValueRanges = valuesOf(kValueRangeNames);

constexpr EnumName<CompareFunction> kCompareFunctionNames[] = {
    {CompareFunction::Never, "NEVER"},           {CompareFunction::Less, "LESS"},
    {CompareFunction::Equal, "EQUAL"},           {CompareFunction::LessOrEqual, "LEQUAL"},
    {CompareFunction::Greater, "GREATER"},       {CompareFunction::NotEqual, "NOTEQUAL"},
    {CompareFunction::GreaterOrEqual, "GEQUAL"}, {CompareFunction::Always, "ALWAYS"},
};
constexpr auto kCompareFunctions = valuesOf(kCompareFunctionNames);

constexpr EnumName<BlendFactor> kBlendFactorNames[] = {
    {BlendFactor::Zero, "ZERO"},
    {BlendFactor::One, "ONE"},
    {BlendFactor::SrcColor, "SRC_COLOR"},
    {BlendFactor::OneMinusSrcColor, "ONE_MINUS_SRC_COLOR"},
    {BlendFactor::DstColor, "DST_COLOR"},
    {BlendFactor::OneMinusDstColor, "ONE_MINUS_DST_COLOR"},
    {BlendFactor::SrcAlpha, "SRC_ALPHA"},
    {BlendFactor::OneMinusSrcAlpha, "ONE_MINUS_SRC_ALPHA"},
    {BlendFactor::DstAlpha, "DST_ALPHA"},
    {BlendFactor::OneMinusDstAlpha, "ONE_MINUS_DST_ALPHA"},
    {BlendFactor::ConstantColor, "CONSTANT_COLOR"},
    {BlendFactor::OneMinusConstantColor, "ONE_MINUS_CONSTANT_COLOR"},
};
constexpr auto kBlendFactors = valuesOf(kBlendFactorNames);

constexpr EnumName<ColorSpace> kColorSpaceNames[] = {
    {ColorSpace::Srgb, "srgb"},
    {ColorSpace::Linear, "linear"},
};
constexpr auto kColorSpaces = valuesOf(kColorSpaceNames);

} // namespace

std::string_view texCoordSourceName(TexCoordSource source) {
    return nameOf(kTexCoordSourceNames, source);
}
std::optional<TexCoordSource> texCoordSourceFromName(std::string_view name) {
    return valueOf(kTexCoordSourceNames, name);
}
std::span<const TexCoordSource> allTexCoordSources() {
    return kTexCoordSources;
}

std::string_view evaluationName(Evaluation evaluation) {
    return nameOf(kEvaluationNames, evaluation);
}
std::optional<Evaluation> evaluationFromName(std::string_view name) {
    return valueOf(kEvaluationNames, name);
}
std::span<const Evaluation> allEvaluations() {
    return kEvaluations;
}

std::string_view proceduralKindName(ProceduralKind kind) {
    return nameOf(kProceduralKindNames, kind);
}
std::optional<ProceduralKind> proceduralKindFromName(std::string_view name) {
    return valueOf(kProceduralKindNames, name);
}
std::span<const ProceduralKind> allProceduralKinds() {
    return kProceduralKinds;
}

std::string_view envModeName(EnvMode mode) {
    return nameOf(kEnvModeNames, mode);
}
std::optional<EnvMode> envModeFromName(std::string_view name) {
    return valueOf(kEnvModeNames, name);
}
std::span<const EnvMode> allEnvModes() {
    return kEnvModes;
}

std::string_view combineFunctionName(CombineFunction function) {
    return nameOf(kCombineFunctionNames, function);
}
std::optional<CombineFunction> combineFunctionFromName(std::string_view name) {
    return valueOf(kCombineFunctionNames, name);
}
std::span<const CombineFunction> allCombineFunctions() {
    return kCombineFunctions;
}

std::string_view combineSourceName(CombineSource source) {
    if (source.kind != SourceKind::TextureUnit) return nameOf(kSingleSourceNames, source.kind);
    if (source.unit < 0 || source.unit >= kMaxTextureUnits) return "?";
    return kTextureUnitNames[source.unit];
}
std::optional<CombineSource> combineSourceFromName(std::string_view name) {
    if (std::optional<SourceKind> kind = valueOf(kSingleSourceNames, name)) return CombineSource{*kind};
    for (int unit = 0; unit < kMaxTextureUnits; ++unit)
        if (kTextureUnitNames[unit] == name) return CombineSource{SourceKind::TextureUnit, unit};
    return std::nullopt;
}
std::span<const CombineSource> allCombineSources() {
    return kCombineSources;
}

std::string_view operandName(Operand operand) {
    return nameOf(kOperandNames, operand);
}
std::optional<Operand> operandFromName(std::string_view name) {
    return valueOf(kOperandNames, name);
}
std::span<const Operand> allOperands() {
    return kOperands;
}

std::string_view primaryColorName(PrimaryColor primary) {
    return nameOf(kPrimaryColorNames, primary);
}
std::optional<PrimaryColor> primaryColorFromName(std::string_view name) {
    return valueOf(kPrimaryColorNames, name);
}
std::span<const PrimaryColor> allPrimaryColors() {
    return kPrimaryColors;
}

std::string_view passTargetName(PassTarget target) {
    return nameOf(kPassTargetNames, target);
}
std::optional<PassTarget> passTargetFromName(std::string_view name) {
    return valueOf(kPassTargetNames, name);
}
std::span<const PassTarget> allPassTargets() {
    return kPassTargets;
}

std::string_view compareFunctionName(CompareFunction function) {
    return nameOf(kCompareFunctionNames, function);
}
std::optional<CompareFunction> compareFunctionFromName(std::string_view name) {
    return valueOf(kCompareFunctionNames, name);
}
std::span<const CompareFunction> allCompareFunctions() {
    return kCompareFunctions;
}

std::string_view blendFactorName(BlendFactor factor) {
    return nameOf(kBlendFactorNames, factor);
}
std::optional<BlendFactor> blendFactorFromName(std::string_view name) {
    return valueOf(kBlendFactorNames, name);
}
std::span<const BlendFactor> allBlendFactors() {
    return kBlendFactors;
}

std::string_view colorSpaceName(ColorSpace colorSpace) {
    return nameOf(kColorSpaceNames, colorSpace);
}
std::optional<ColorSpace> colorSpaceFromName(std::string_view name) {
    return valueOf(kColorSpaceNames, name);
}
std::span<const ColorSpace> allColorSpaces() {
    return kColorSpaces;
}

std::string_view bumpVariantName(BumpVariant variant) {
    return nameOf(kBumpVariantNames, variant);
}
std::optional<BumpVariant> bumpVariantFromName(std::string_view name) {
    return valueOf(kBumpVariantNames, name);
}
std::span<const BumpVariant> allBumpVariants() {
    return kBumpVariants;
}

std::string_view bumpStorageName(BumpStorage storage) {
    return nameOf(kBumpStorageNames, storage);
}
std::optional<BumpStorage> bumpStorageFromName(std::string_view name) {
    return valueOf(kBumpStorageNames, name);
}
std::span<const BumpStorage> allBumpStorages() {
    return kBumpStorages;
}

std::string_view texGenModeName(TexGenMode mode) {
    return nameOf(kTexGenModeNames, mode);
}
std::optional<TexGenMode> texGenModeFromName(std::string_view name) {
    return valueOf(kTexGenModeNames, name);
}
std::span<const TexGenMode> allTexGenModes() {
    return kTexGenModes;
}

std::string_view cullModeName(CullMode mode) {
    return nameOf(kCullModeNames, mode);
}
std::optional<CullMode> cullModeFromName(std::string_view name) {
    return valueOf(kCullModeNames, name);
}
std::span<const CullMode> allCullModes() {
    return kCullModes;
}

std::string_view valueRangeName(ValueRange range) {
    return nameOf(kValueRangeNames, range);
}
std::optional<ValueRange> valueRangeFromName(std::string_view name) {
    return valueOf(kValueRangeNames, name);
}
std::span<const ValueRange> allValueRanges() {
    return kValueRanges;
}

} // namespace texgraph
