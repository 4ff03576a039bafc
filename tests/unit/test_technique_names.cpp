// The name table of every technique enumeration: each value has the OpenGL spelling, names read back to the
// value, and anything else is unknown.
#include "texgraph/technique_names.hpp"

#include <gtest/gtest.h>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace texgraph;

// Checks the expected table against the three functions of one enumeration: the listing holds exactly the
// expected values in order, names round-trip, and the names are distinct.
template <typename Enum>
void expectTable(const std::vector<std::pair<Enum, std::string>>& expected, std::string_view (*name)(Enum),
                 std::optional<Enum> (*fromName)(std::string_view), std::span<const Enum> (*all)()) {
    ASSERT_EQ(all().size(), expected.size());
    std::set<std::string> distinct;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        const auto& [value, spelling] = expected[i];
        EXPECT_TRUE(all()[i] == value) << spelling;
        EXPECT_EQ(name(value), spelling);
        EXPECT_EQ(fromName(spelling), value) << spelling;
        EXPECT_EQ(fromName(name(value)), value) << spelling;
        distinct.insert(spelling);
    }
    EXPECT_EQ(distinct.size(), expected.size());
    for (const char* unknown : {"", "?", "modulate", " MODULATE", "REPLACE ", "SRGB", "TEXTURE32", "NOPE"}) {
        bool listed = false;
        for (const auto& entry : expected)
            listed = listed || entry.second == unknown;
        if (!listed) EXPECT_EQ(fromName(unknown), std::nullopt) << unknown;
    }
}

} // namespace

TEST(TechniqueNames, TexCoordSource) {
    expectTable<TexCoordSource>({{TexCoordSource::Uv0, "UV0"},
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
                                 {TexCoordSource::EnvironmentParaboloidBack, "ENV_PARABOLOID_BACK"}},
                                texCoordSourceName, texCoordSourceFromName, allTexCoordSources);
}

TEST(TechniqueNames, Evaluation) {
    expectTable<Evaluation>({{Evaluation::PerVertex, "PER_VERTEX"}, {Evaluation::PerPixel, "PER_PIXEL"}},
                            evaluationName, evaluationFromName, allEvaluations);
}

TEST(TechniqueNames, ProceduralKind) {
    expectTable<ProceduralKind>({{ProceduralKind::Checker, "CHECKER"},
                                 {ProceduralKind::Bricks, "BRICKS"},
                                 {ProceduralKind::Noise, "NOISE"},
                                 {ProceduralKind::Foliage, "FOLIAGE"},
                                 {ProceduralKind::SineBumps, "SINE_BUMPS"}},
                                proceduralKindName, proceduralKindFromName, allProceduralKinds);
}

TEST(TechniqueNames, EnvMode) {
    expectTable<EnvMode>({{EnvMode::Replace, "REPLACE"},
                          {EnvMode::Modulate, "MODULATE"},
                          {EnvMode::Decal, "DECAL"},
                          {EnvMode::Blend, "BLEND"},
                          {EnvMode::Add, "ADD"},
                          {EnvMode::Combine, "COMBINE"}},
                         envModeName, envModeFromName, allEnvModes);
}

TEST(TechniqueNames, CombineFunction) {
    expectTable<CombineFunction>(
        {{CombineFunction::Replace, "REPLACE"},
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
         {CombineFunction::Clearcoat, "CLEARCOAT"}},
        combineFunctionName, combineFunctionFromName, allCombineFunctions);
}

TEST(TechniqueNames, Operand) {
    expectTable<Operand>({{Operand::SrcColor, "SRC_COLOR"},
                          {Operand::OneMinusSrcColor, "ONE_MINUS_SRC_COLOR"},
                          {Operand::SrcAlpha, "SRC_ALPHA"},
                          {Operand::OneMinusSrcAlpha, "ONE_MINUS_SRC_ALPHA"}},
                         operandName, operandFromName, allOperands);
}

TEST(TechniqueNames, PrimaryColor) {
    expectTable<PrimaryColor>({{PrimaryColor::VertexColor, "VERTEX_COLOR"},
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
                               {PrimaryColor::SurfaceTexCoord1, "SURFACE_TEXCOORD_1"}},
                              primaryColorName, primaryColorFromName, allPrimaryColors);
}

TEST(TechniqueNames, PassTarget) {
    expectTable<PassTarget>({{PassTarget::SameFragment, "SAME_FRAGMENT"},
                             {PassTarget::CubeMap, "CUBE_MAP"},
                             {PassTarget::Framebuffer, "FRAMEBUFFER"}},
                            passTargetName, passTargetFromName, allPassTargets);
}

TEST(TechniqueNames, TexGenMode) {
    expectTable<TexGenMode>({{TexGenMode::Off, "OFF"},
                             {TexGenMode::ObjectLinear, "OBJECT_LINEAR"},
                             {TexGenMode::EyeLinear, "EYE_LINEAR"},
                             {TexGenMode::SphereMap, "SPHERE_MAP"},
                             {TexGenMode::ReflectionMap, "REFLECTION_MAP"},
                             {TexGenMode::NormalMap, "NORMAL_MAP"}},
                            texGenModeName, texGenModeFromName, allTexGenModes);
}

TEST(TechniqueNames, CullMode) {
    expectTable<CullMode>({{CullMode::None, "NONE"}, {CullMode::Back, "BACK"}, {CullMode::Front, "FRONT"}},
                          cullModeName, cullModeFromName, allCullModes);
}

TEST(TechniqueNames, ValueRange) {
    expectTable<ValueRange>({{ValueRange::Unit, "UNIT"}, {ValueRange::Unbounded, "UNBOUNDED"}},
                            valueRangeName, valueRangeFromName, allValueRanges);
}

TEST(TechniqueNames, BumpVariant) {
    expectTable<BumpVariant>({{BumpVariant::None, "NONE"},
                              {BumpVariant::Precomputed, "PRECOMPUTED"},
                              {BumpVariant::ForwardDifference, "FORWARD_DIFFERENCE"},
                              {BumpVariant::CentralDifference, "CENTRAL_DIFFERENCE"},
                              {BumpVariant::NormalMap, "NORMAL_MAP"},
                              {BumpVariant::SuppliedNormalMap, "SUPPLIED_NORMAL_MAP"}},
                             bumpVariantName, bumpVariantFromName, allBumpVariants);
}

TEST(TechniqueNames, BumpStorage) {
    expectTable<BumpStorage>(
        {{BumpStorage::Rg8, "RG8"}, {BumpStorage::Rg16F, "RG16F"}, {BumpStorage::Rg32F, "RG32F"}},
        bumpStorageName, bumpStorageFromName, allBumpStorages);
}

TEST(TechniqueNames, CompareFunction) {
    expectTable<CompareFunction>({{CompareFunction::Never, "NEVER"},
                                  {CompareFunction::Less, "LESS"},
                                  {CompareFunction::Equal, "EQUAL"},
                                  {CompareFunction::LessOrEqual, "LEQUAL"},
                                  {CompareFunction::Greater, "GREATER"},
                                  {CompareFunction::NotEqual, "NOTEQUAL"},
                                  {CompareFunction::GreaterOrEqual, "GEQUAL"},
                                  {CompareFunction::Always, "ALWAYS"}},
                                 compareFunctionName, compareFunctionFromName, allCompareFunctions);
}

TEST(TechniqueNames, BlendFactor) {
    expectTable<BlendFactor>({{BlendFactor::Zero, "ZERO"},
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
                              {BlendFactor::OneMinusConstantColor, "ONE_MINUS_CONSTANT_COLOR"}},
                             blendFactorName, blendFactorFromName, allBlendFactors);
}

TEST(TechniqueNames, ColorSpace) {
    expectTable<ColorSpace>({{ColorSpace::Srgb, "srgb"}, {ColorSpace::Linear, "linear"}}, colorSpaceName,
                            colorSpaceFromName, allColorSpaces);
}

TEST(TechniqueNames, CombineSourceIncludesEveryTextureUnit) {
    std::vector<std::pair<CombineSource, std::string>> expected{
        {CombineSource{SourceKind::Texture}, "TEXTURE"}};
    for (int unit = 0; unit < kMaxTextureUnits; ++unit)
        expected.push_back({CombineSource{SourceKind::TextureUnit, unit}, "TEXTURE" + std::to_string(unit)});
    expected.push_back({CombineSource{SourceKind::Constant}, "CONSTANT"});
    expected.push_back({CombineSource{SourceKind::PrimaryColor}, "PRIMARY_COLOR"});
    expected.push_back({CombineSource{SourceKind::Previous}, "PREVIOUS"});
    expectTable<CombineSource>(expected, combineSourceName, combineSourceFromName, allCombineSources);
    EXPECT_EQ(combineSourceName({SourceKind::TextureUnit, 3}), "TEXTURE3");
}

TEST(TechniqueNames, TextureUnitNamesAreExact) {
    for (const char* unknown : {"TEXTURE32", "TEXTURE-1", "TEXTURE07", "TEXTURE+1", "TEXTURE 1", "TEXTURE1x"})
        EXPECT_EQ(combineSourceFromName(unknown), std::nullopt) << unknown;
    EXPECT_EQ(combineSourceName({SourceKind::TextureUnit, kMaxTextureUnits}), "?");
    EXPECT_EQ(combineSourceName({SourceKind::TextureUnit, -1}), "?");
}

TEST(TechniqueNames, ValueOutsideTheEnumerationIsQuestionMark) {
    EXPECT_EQ(envModeName(static_cast<EnvMode>(99)), "?");
    EXPECT_EQ(blendFactorName(static_cast<BlendFactor>(-1)), "?");
}
