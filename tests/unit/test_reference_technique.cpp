// The CPU reference of texgen, the combine chain and the alpha test. Every expectation is written out by
// hand from the reference page's formulas (docs: glTexEnv, ARB_texture_env_combine/dot3, glTexGen,
// glAlphaFunc), never computed through combine_table, so these tests check the table as well.
#include "reference/reference_technique.hpp"
#include "texgraph/error.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace texgraph {
namespace {

using glm::dvec3;
using glm::dvec4;

// Distinct, binary-exact values, so a wrong source is visible and products are exact.
const dvec4 kPrimary{0.5, 0.25, 0.75, 0.625};                  // Cp, Ap (stage 0's PREVIOUS too)
const dvec4 kTexel{0.375, 0.125, 0.875, 0.25};                 // the RGBA source of Cs, As
const glm::vec4 kConstant{0.0625f, 0.5625f, 0.3125f, 0.8125f}; // Cc, Ac

const dvec3 Cp{0.5, 0.25, 0.75};
const double Ap = 0.625;
const dvec3 Cc{0.0625, 0.5625, 0.3125};
const double Ac = 0.8125;

dvec3 clamp01(const dvec3& v) {
    return glm::clamp(v, 0.0, 1.0);
}
double clamp01(double v) {
    return std::clamp(v, 0.0, 1.0);
}

void expectColor(const dvec4& actual, const dvec3& rgb, double alpha) {
    EXPECT_NEAR(actual.r, rgb.r, 1e-12);
    EXPECT_NEAR(actual.g, rgb.g, 1e-12);
    EXPECT_NEAR(actual.b, rgb.b, 1e-12);
    EXPECT_NEAR(actual.a, alpha, 1e-12);
}

Stage envStage(EnvMode mode, BaseFormat format) {
    Stage stage;
    stage.mode = mode;
    stage.texture.baseFormat = format;
    stage.constant = kConstant;
    return stage;
}

dvec4 runOneStage(const Stage& stage, const dvec4& texture) {
    const std::vector<dvec4> textures{texture};
    return referenceCombineChain({stage}, textures, kPrimary, std::nullopt);
}

// ---- GL_TEXTURE_ENV_MODE: the reference page's table, cell by cell
// -----------------------------------------

// What the shader sees of kTexel for each base format (the page's Cs/As table), written out.
struct FormatView {
    BaseFormat format;
    const char* name;
    dvec4 seen;
};
const FormatView kAlpha{BaseFormat::Alpha, "ALPHA", {0, 0, 0, 0.25}};
const FormatView kLuminance{BaseFormat::Luminance, "LUMINANCE", {0.375, 0.375, 0.375, 1}};
const FormatView kLuminanceAlpha{BaseFormat::LuminanceAlpha, "LUMINANCE_ALPHA", {0.375, 0.375, 0.375, 0.25}};
const FormatView kIntensity{BaseFormat::Intensity, "INTENSITY", {0.375, 0.375, 0.375, 0.375}};
const FormatView kRgb{BaseFormat::Rgb, "RGB", {0.375, 0.125, 0.875, 1}};
const FormatView kRgba{BaseFormat::Rgba, "RGBA", kTexel};

struct EnvCell {
    EnvMode mode;
    const char* modeName;
    FormatView view;
    dvec3 rgb;
    double alpha;
};

std::vector<EnvCell> envModeTable() {
    const dvec3 L{0.375}, RGB{0.375, 0.125, 0.875}, I{0.375};
    const double LA_A = 0.25, RGBA_A = 0.25, ALPHA_A = 0.25, I_A = 0.375;
    using M = EnvMode;
    return {
        // REPLACE
        {M::Replace, "REPLACE", kLuminance, L, Ap},
        {M::Replace, "REPLACE", kRgb, RGB, Ap},
        {M::Replace, "REPLACE", kLuminanceAlpha, L, LA_A},
        {M::Replace, "REPLACE", kRgba, RGB, RGBA_A},
        {M::Replace, "REPLACE", kAlpha, Cp, ALPHA_A},
        {M::Replace, "REPLACE", kIntensity, I, I_A},
        // MODULATE
        {M::Modulate, "MODULATE", kLuminance, Cp * L, Ap},
        {M::Modulate, "MODULATE", kRgb, Cp * RGB, Ap},
        {M::Modulate, "MODULATE", kLuminanceAlpha, Cp * L, Ap * LA_A},
        {M::Modulate, "MODULATE", kRgba, Cp * RGB, Ap * RGBA_A},
        {M::Modulate, "MODULATE", kAlpha, Cp, Ap * ALPHA_A},
        {M::Modulate, "MODULATE", kIntensity, Cp * I, Ap * I_A},
        // DECAL (defined for RGB and RGBA only: see DecalOnAnyOtherBaseFormatThrowsNamingTheStage)
        {M::Decal, "DECAL", kRgb, RGB, Ap},
        {M::Decal, "DECAL", kRgba, Cp * (1 - RGBA_A) + RGB * RGBA_A, Ap},
        // BLEND
        {M::Blend, "BLEND", kLuminance, Cp * (1.0 - L) + Cc * L, Ap},
        {M::Blend, "BLEND", kRgb, Cp * (1.0 - RGB) + Cc * RGB, Ap},
        {M::Blend, "BLEND", kLuminanceAlpha, Cp * (1.0 - L) + Cc * L, Ap * LA_A},
        {M::Blend, "BLEND", kRgba, Cp * (1.0 - RGB) + Cc * RGB, Ap * RGBA_A},
        {M::Blend, "BLEND", kAlpha, Cp, Ap * ALPHA_A},
        {M::Blend, "BLEND", kIntensity, Cp * (1.0 - I) + Cc * I, Ap * (1 - I_A) + Ac * I_A},
        // ADD
        {M::Add, "ADD", kLuminance, clamp01(Cp + L), Ap},
        {M::Add, "ADD", kRgb, clamp01(Cp + RGB), Ap},
        {M::Add, "ADD", kLuminanceAlpha, clamp01(Cp + L), Ap * LA_A},
        {M::Add, "ADD", kRgba, clamp01(Cp + RGB), Ap * RGBA_A},
        {M::Add, "ADD", kAlpha, Cp, Ap * ALPHA_A},
        {M::Add, "ADD", kIntensity, clamp01(Cp + I), clamp01(Ap + I_A)},
    };
}

TEST(ReferenceEnvMode, EveryModeOnEveryBaseFormatMatchesTheTable) {
    for (const EnvCell& cell : envModeTable()) {
        SCOPED_TRACE(std::string(cell.modeName) + " on " + cell.view.name);
        expectColor(runOneStage(envStage(cell.mode, cell.view.format), cell.view.seen), cell.rgb, cell.alpha);
    }
}

TEST(ReferenceEnvMode, DefaultStageIsModulate) {
    Stage stage;
    expectColor(runOneStage(stage, kTexel), Cp * dvec3(kTexel), Ap * kTexel.a);
}

// OpenGL's table of texture functions leaves DECAL undefined for ALPHA, LUMINANCE, LUMINANCE_ALPHA and
// INTENSITY; all four are refused alike.
TEST(ReferenceEnvMode, DecalOnAnyOtherBaseFormatThrowsNamingTheStage) {
    for (const FormatView& view : {kAlpha, kLuminance, kLuminanceAlpha, kIntensity}) {
        SCOPED_TRACE(view.name);
        const std::vector<Stage> stages{envStage(EnvMode::Modulate, BaseFormat::Rgba),
                                        envStage(EnvMode::Decal, view.format)};
        const std::vector<dvec4> textures{kTexel, view.seen};
        try {
            referenceCombineChain(stages, textures, kPrimary, std::nullopt);
            ADD_FAILURE() << "DECAL on " << view.name << " did not throw";
        } catch (const Error& error) {
            EXPECT_NE(std::string(error.what()).find("stages[1]"), std::string::npos) << error.what();
        }
    }
}

// ---- GL_COMBINE ------------------------------------------------------------------------------------------

const CombineSource kTex{SourceKind::Texture};
const CombineSource kPrev{SourceKind::Previous};
const CombineSource kConst{SourceKind::Constant};
const CombineSource kPrimaryColor{SourceKind::PrimaryColor};

CombineChannel channel(CombineFunction function, std::array<CombineSource, 3> sources,
                       std::array<Operand, 3> operands, int scale = 1) {
    return CombineChannel{.function = function, .sources = sources, .operands = operands, .scale = scale};
}

constexpr std::array<Operand, 3> kColors{Operand::SrcColor, Operand::SrcColor, Operand::SrcColor};
constexpr std::array<Operand, 3> kAlphas{Operand::SrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha};

// Keeps one channel known while the other is under test.
const CombineChannel kRgbIsTexture = channel(CombineFunction::Replace, {kTex, kPrev, kConst}, kColors);
const CombineChannel kAlphaIsTexture = channel(CombineFunction::Replace, {kTex, kPrev, kConst}, kAlphas);

Stage combineStage(const CombineChannel& rgb, const CombineChannel& alpha) {
    Stage stage;
    stage.mode = EnvMode::Combine;
    stage.combine = Combine{.rgb = rgb, .alpha = alpha};
    stage.constant = kConstant;
    return stage;
}

TEST(ReferenceCombine, EveryRgbFunction) {
    // Arg0 = TEXTURE, Arg1 = PREVIOUS, Arg2 = CONSTANT, all SRC_COLOR.
    const dvec3 Cs{0.375, 0.125, 0.875};
    const double As = 0.25;
    struct Case {
        CombineFunction function;
        const char* name;
        dvec3 expected;
    };
    const Case cases[] = {
        {CombineFunction::Replace, "REPLACE", Cs},
        {CombineFunction::Modulate, "MODULATE", Cs * Cp},
        {CombineFunction::Add, "ADD", clamp01(Cs + Cp)},
        {CombineFunction::AddSigned, "ADD_SIGNED", clamp01(Cs + Cp - 0.5)},
        {CombineFunction::Interpolate, "INTERPOLATE", Cs * Cc + Cp * (1.0 - Cc)},
        {CombineFunction::Subtract, "SUBTRACT", clamp01(Cs - Cp)},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const Stage stage =
            combineStage(channel(c.function, {kTex, kPrev, kConst}, kColors), kAlphaIsTexture);
        expectColor(runOneStage(stage, kTexel), c.expected, As);
    }
    // The values are chosen so that the clamps matter: ADD's blue is 1.625, ADD_SIGNED's green -0.125.
    EXPECT_DOUBLE_EQ(clamp01(Cs + Cp).b, 1.0);
    EXPECT_DOUBLE_EQ(clamp01(Cs + Cp - 0.5).g, 0.0);
}

TEST(ReferenceCombine, EveryAlphaFunction) {
    // Arg0 = PREVIOUS (Ap), Arg1 = TEXTURE (As), Arg2 = CONSTANT (Ac).
    const dvec3 Cs{0.375, 0.125, 0.875};
    const double As = 0.25;
    struct Case {
        CombineFunction function;
        const char* name;
        double expected;
    };
    const Case cases[] = {
        {CombineFunction::Replace, "REPLACE", Ap},
        {CombineFunction::Modulate, "MODULATE", Ap * As},
        {CombineFunction::Add, "ADD", Ap + As},
        {CombineFunction::AddSigned, "ADD_SIGNED", Ap + As - 0.5},
        {CombineFunction::Interpolate, "INTERPOLATE", Ap * Ac + As * (1 - Ac)},
        {CombineFunction::Subtract, "SUBTRACT", Ap - As},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const Stage stage = combineStage(kRgbIsTexture, channel(c.function, {kPrev, kTex, kConst}, kAlphas));
        expectColor(runOneStage(stage, kTexel), Cs, c.expected);
    }
}

TEST(ReferenceCombine, Dot3IsNotAnAlphaFunction) {
    for (const auto function : {CombineFunction::Dot3Rgb, CombineFunction::Dot3Rgba}) {
        const Stage stage = combineStage(kRgbIsTexture, channel(function, {kTex, kPrev, kConst}, kAlphas));
        EXPECT_THROW(runOneStage(stage, kTexel), Error);
    }
}

TEST(ReferenceCombine, EverySourceKind) {
    // Stage 0 MODULATEs (RGBA) so that PREVIOUS differs from PRIMARY_COLOR; stage 1 REPLACEs with the source
    // under test in both channels, and has its own constant.
    const dvec4 texture0 = kTexel;
    const dvec4 texture1{0.6875, 0.9375, 0.4375, 0.5625};
    const dvec4 stage1Constant{0.1875, 0.3125, 0.4375, 0.9375};
    const dvec4 stage0Result = kPrimary * texture0; // (0.1875, 0.03125, 0.65625, 0.15625)
    struct Case {
        CombineSource source;
        const char* name;
        dvec4 expected;
    };
    const Case cases[] = {
        {kTex, "TEXTURE", texture1},
        {CombineSource{SourceKind::TextureUnit, 0}, "TEXTURE0", texture0},
        {CombineSource{SourceKind::TextureUnit, 1}, "TEXTURE1", texture1},
        {kConst, "CONSTANT", stage1Constant},
        {kPrimaryColor, "PRIMARY_COLOR", kPrimary},
        {kPrev, "PREVIOUS", stage0Result},
    };
    const std::vector<dvec4> textures{texture0, texture1};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        Stage stage1 = combineStage(channel(CombineFunction::Replace, {c.source, kTex, kTex}, kColors),
                                    channel(CombineFunction::Replace, {c.source, kTex, kTex}, kAlphas));
        stage1.constant = glm::vec4(stage1Constant);
        const std::vector<Stage> stages{envStage(EnvMode::Modulate, BaseFormat::Rgba), stage1};
        expectColor(referenceCombineChain(stages, textures, kPrimary, std::nullopt), dvec3(c.expected),
                    c.expected.a);
    }
}

TEST(ReferenceCombine, EveryRgbOperand) {
    const dvec3 Cs{0.375, 0.125, 0.875};
    const double As = 0.25;
    struct Case {
        Operand operand;
        const char* name;
        dvec3 expected;
    };
    const Case cases[] = {
        {Operand::SrcColor, "SRC_COLOR", Cs},
        {Operand::OneMinusSrcColor, "ONE_MINUS_SRC_COLOR", 1.0 - Cs},
        {Operand::SrcAlpha, "SRC_ALPHA", dvec3(As)},
        {Operand::OneMinusSrcAlpha, "ONE_MINUS_SRC_ALPHA", dvec3(1 - As)},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const auto rgb = channel(CombineFunction::Replace, {kTex, kPrev, kConst},
                                 {c.operand, Operand::SrcColor, Operand::SrcColor});
        expectColor(runOneStage(combineStage(rgb, kAlphaIsTexture), kTexel), c.expected, As);
    }
}

TEST(ReferenceCombine, EveryAlphaOperand) {
    const dvec3 Cs{0.375, 0.125, 0.875};
    const auto alpha = [](Operand operand) {
        return channel(CombineFunction::Replace, {kTex, kPrev, kConst},
                       {operand, Operand::SrcAlpha, Operand::SrcAlpha});
    };
    expectColor(runOneStage(combineStage(kRgbIsTexture, alpha(Operand::SrcAlpha)), kTexel), Cs, 0.25);
    expectColor(runOneStage(combineStage(kRgbIsTexture, alpha(Operand::OneMinusSrcAlpha)), kTexel), Cs, 0.75);
}

TEST(ReferenceCombine, OperandsApplyToTheirOwnArgument) {
    // MODULATE(Cs, 1 - Cp) and INTERPOLATE(Cs, Cp, 1 - Ac): operands 1 and 2 are not operand 0's.
    const dvec3 Cs{0.375, 0.125, 0.875};
    const auto modulate = channel(CombineFunction::Modulate, {kTex, kPrev, kConst},
                                  {Operand::SrcColor, Operand::OneMinusSrcColor, Operand::SrcColor});
    expectColor(runOneStage(combineStage(modulate, kAlphaIsTexture), kTexel), Cs * (1.0 - Cp), 0.25);
    const auto interpolate = channel(CombineFunction::Interpolate, {kTex, kPrev, kConst},
                                     {Operand::SrcColor, Operand::SrcColor, Operand::OneMinusSrcAlpha});
    expectColor(runOneStage(combineStage(interpolate, kAlphaIsTexture), kTexel),
                Cs * (1 - Ac) + Cp * (1 - (1 - Ac)), 0.25);
    const auto alphaInterpolate = channel(CombineFunction::Interpolate, {kTex, kPrev, kConst},
                                          {Operand::OneMinusSrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha});
    expectColor(runOneStage(combineStage(kRgbIsTexture, alphaInterpolate), kTexel), Cs,
                (1 - 0.25) * Ac + Ap * (1 - Ac));
}

TEST(ReferenceCombine, ScaleTwoAndFourThenClamp) {
    const dvec3 Cs{0.375, 0.125, 0.875};
    const double As = 0.25;
    for (const int scale : {2, 4}) {
        SCOPED_TRACE(scale);
        const auto rgb = channel(CombineFunction::Modulate, {kTex, kPrev, kConst}, kColors, scale);
        const auto alpha = channel(CombineFunction::Modulate, {kTex, kPrev, kConst}, kAlphas, scale);
        expectColor(runOneStage(combineStage(rgb, alpha), kTexel), clamp01(Cs * Cp * double(scale)),
                    clamp01(As * Ap * scale));
    }
    // Cs * Cp = (0.1875, 0.03125, 0.65625): x2 clamps blue, x4 gives (0.75, 0.125, 1).
    const auto rgb4 = channel(CombineFunction::Modulate, {kTex, kPrev, kConst}, kColors, 4);
    expectColor(runOneStage(combineStage(rgb4, kAlphaIsTexture), kTexel), dvec3(0.75, 0.125, 1.0), As);
    const auto alphaAdd2 = channel(CombineFunction::Add, {kTex, kPrev, kConst}, kAlphas, 2);
    expectColor(runOneStage(combineStage(kRgbIsTexture, alphaAdd2), kTexel), Cs, 1.0); // 2 * 0.875
}

TEST(ReferenceCombine, ScaleOtherThanOneTwoFourThrows) {
    const auto rgb = channel(CombineFunction::Modulate, {kTex, kPrev, kConst}, kColors, 3);
    EXPECT_THROW(runOneStage(combineStage(rgb, kAlphaIsTexture), kTexel), Error);
}

TEST(ReferenceCombine, Dot3RgbKeepsTheAlphaFunction) {
    // 4 ((0.75-.5)(1-.5) + (0.625-.5)(0.75-.5) + (0.5-.5)(0.5-.5)) = 4 (0.125 + 0.03125) = 0.625
    const dvec4 texture{0.75, 0.625, 0.5, 0.25};
    const dvec4 primary{1.0, 0.75, 0.5, 0.625};
    const auto dot3 = channel(CombineFunction::Dot3Rgb, {kTex, kPrev, kConst}, kColors);
    const std::vector<dvec4> textures{texture};
    expectColor(referenceCombineChain({combineStage(dot3, kAlphaIsTexture)}, textures, primary, std::nullopt),
                dvec3(0.625), 0.25);
}

TEST(ReferenceCombine, Dot3RgbaWritesAlphaAndIgnoresTheAlphaFunction) {
    const dvec4 texture{0.75, 0.625, 0.5, 0.25};
    const dvec4 primary{1.0, 0.75, 0.5, 0.625};
    const std::vector<dvec4> textures{texture};
    const auto dot3 = channel(CombineFunction::Dot3Rgba, {kTex, kPrev, kConst}, kColors);
    expectColor(referenceCombineChain({combineStage(dot3, kAlphaIsTexture)}, textures, primary, std::nullopt),
                dvec3(0.625), 0.625);
    const auto dot3Scaled = channel(CombineFunction::Dot3Rgba, {kTex, kPrev, kConst}, kColors, 2);
    // RGB_SCALE 2 scales the colour (1.25, clamped); alpha keeps ALPHA_SCALE 1.
    expectColor(
        referenceCombineChain({combineStage(dot3Scaled, kAlphaIsTexture)}, textures, primary, std::nullopt),
        dvec3(1.0), 0.625);
    // Opposite signs about 0.5 give a negative dot product, clamped to 0: 4 (-0.25 * 0.25) * 3 axes.
    const std::vector<dvec4> darkTexture{dvec4(0.25, 0.25, 0.25, 1.0)};
    expectColor(
        referenceCombineChain({combineStage(dot3, kAlphaIsTexture)}, darkTexture, dvec4(0.75), std::nullopt),
        dvec3(0.0), 0.0);
}

// ARB_texture_env_dot3 places the dot product in alpha and then scales each channel by its own scale:
// RGB_SCALE for colour, ALPHA_SCALE for alpha (OpenGL and Mesa agree; the alpha function is ignored).
TEST(ReferenceCombine, Dot3RgbaScalesAlphaByAlphaScale) {
    // 4 ((0.625 - 0.5)(1 - 0.5) + 0 + 0) = 0.25
    const std::vector<dvec4> textures{dvec4(0.625, 0.5, 0.5, 0.9)};
    const dvec4 primary{1.0, 0.75, 0.5, 0.625};
    struct Case {
        int rgbScale, alphaScale;
        double rgb, alpha;
    };
    for (const auto& [rgbScale, alphaScale, rgb, alpha] :
         {Case{1, 4, 0.25, 1.0}, Case{4, 1, 1.0, 0.25}, Case{1, 2, 0.25, 0.5}, Case{2, 1, 0.5, 0.25}}) {
        SCOPED_TRACE("RGB_SCALE " + std::to_string(rgbScale) + ", ALPHA_SCALE " + std::to_string(alphaScale));
        const auto dot3 = channel(CombineFunction::Dot3Rgba, {kTex, kPrev, kConst}, kColors, rgbScale);
        const auto ignored = channel(CombineFunction::Replace, {kTex, kPrev, kConst}, kAlphas, alphaScale);
        expectColor(referenceCombineChain({combineStage(dot3, ignored)}, textures, primary, std::nullopt),
                    dvec3(rgb), alpha);
    }
}

TEST(ReferenceCombine, ArgumentsAFunctionDoesNotReadAreNotEvaluated) {
    // REPLACE reads Arg0 only; Arg1/Arg2 name units that do not exist.
    const auto rgb =
        channel(CombineFunction::Replace,
                {kTex, CombineSource{SourceKind::TextureUnit, 7}, CombineSource{SourceKind::TextureUnit, 9}},
                kColors);
    const auto alpha =
        channel(CombineFunction::Replace,
                {kTex, CombineSource{SourceKind::TextureUnit, 7}, CombineSource{SourceKind::TextureUnit, 9}},
                kAlphas);
    expectColor(runOneStage(combineStage(rgb, alpha), kTexel), dvec3(kTexel), kTexel.a);
}

TEST(ReferenceCombine, ReadingAMissingTextureThrowsNamingTheStage) {
    const auto rgb = channel(CombineFunction::Modulate,
                             {kPrev, CombineSource{SourceKind::TextureUnit, 5}, kConst}, kColors);
    const std::vector<Stage> stages{envStage(EnvMode::Modulate, BaseFormat::Rgba),
                                    combineStage(rgb, kAlphaIsTexture)};
    const std::vector<dvec4> textures{kTexel, kTexel};
    try {
        referenceCombineChain(stages, textures, kPrimary, std::nullopt);
        ADD_FAILURE() << "TEXTURE5 of two textures did not throw";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("stages[1]"), std::string::npos) << error.what();
    }
    // TEXTURE of a stage without a texture value is as wrong.
    const std::vector<dvec4> oneTexture{kTexel};
    const std::vector<Stage> twoModulates{envStage(EnvMode::Modulate, BaseFormat::Rgba),
                                          envStage(EnvMode::Modulate, BaseFormat::Rgba)};
    EXPECT_THROW(referenceCombineChain(twoModulates, oneTexture, kPrimary, std::nullopt), Error);
}

TEST(ReferenceCombine, AnEmptyChainGivesThePrimaryColour) {
    expectColor(referenceCombineChain({}, {}, kPrimary, std::nullopt), Cp, Ap);
}

// ---- Quantization of a multi-pass chain ------------------------------------------------------------------

TEST(ReferenceChainQuantization, EveryStageIsRoundedToTheFramebuffer) {
    // Stage 0: 0.5 * 0.3 = 0.15, stored as round(38.25) / 255 = 38/255. Stage 1: x4 = 152/255 (0.596...),
    // where rounding only the final 0.6 would give 153/255.
    Stage times4 = combineStage(channel(CombineFunction::Modulate, {kTex, kPrev, kConst}, kColors, 4),
                                channel(CombineFunction::Modulate, {kTex, kPrev, kConst}, kAlphas, 1));
    const std::vector<Stage> stages{envStage(EnvMode::Modulate, BaseFormat::Rgba), times4};
    const std::vector<dvec4> textures{dvec4(0.3, 0.3, 0.3, 1.0), dvec4(1.0)};
    const dvec4 primary{0.5, 0.5, 0.5, 1.0};
    expectColor(referenceCombineChain(stages, textures, primary, 8), dvec3(152.0 / 255.0), 1.0);
    expectColor(referenceCombineChain(stages, textures, primary, std::nullopt), dvec3(0.6), 1.0);
    // 4 bits: 0.15 * 15 = 2.25 -> 2/15, then x4 = 8/15.
    expectColor(referenceCombineChain(stages, textures, primary, 4), dvec3(8.0 / 15.0), 1.0);
}

TEST(ReferenceChainQuantization, NonsenseBitCountsThrow) {
    EXPECT_THROW(referenceCombineChain({}, {}, kPrimary, 0), Error);
}

// ---- Texture coordinate generation -----------------------------------------------------------------------

void expectCoord(const dvec4& actual, const dvec4& expected, double tolerance = 1e-12) {
    for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

ReferenceVertex vertexSeenFrom(const dvec3& eyePosition, const dvec3& eyeNormal) {
    ReferenceVertex vertex;
    vertex.eyePosition = dvec4(eyePosition, 1.0);
    vertex.eyeNormal = eyeNormal;
    return vertex;
}

TEST(ReferenceTexGen, UvSetsPassThrough) {
    ReferenceVertex vertex;
    vertex.uv0 = {0.25, 0.75};
    vertex.uv1 = {0.5, 0.125};
    expectCoord(referenceTexCoord(TexCoordDesc{.source = TexCoordSource::Uv0}, vertex), {0.25, 0.75, 0, 1});
    expectCoord(referenceTexCoord(TexCoordDesc{.source = TexCoordSource::Uv1}, vertex), {0.5, 0.125, 0, 1});
}

TEST(ReferenceTexGen, ObjectLinearIsPlaneDotObjectPosition) {
    TexCoordDesc texCoord{.source = TexCoordSource::ObjectLinear};
    texCoord.planes = {glm::vec4(1, 2, 0, 0.5f), glm::vec4(0, 0, 1, -1), glm::vec4(0, 1, 0, 0),
                       glm::vec4(0, 0, 0, 2)};
    ReferenceVertex vertex;
    vertex.objectPosition = {0.5, 0.25, 2.0, 1.0};
    vertex.eyePosition = {9, 9, 9, 1}; // must not be read
    // s = 0.5 + 0.5 + 0.5, t = 2 - 1, r = 0.25, q = 2.
    expectCoord(referenceTexCoord(texCoord, vertex), {1.5, 1.0, 0.25, 2.0});
}

TEST(ReferenceTexGen, EyeLinearMeasuresInTheSpaceThePlanesWereGivenIn) {
    // Planes x, y, z, 1 given under M = translate(1,2,3) * scale(2): eye point (3,5,7) is M * (1, 1.5, 2).
    TexCoordDesc texCoord{.source = TexCoordSource::EyeLinear};
    texCoord.planes = {glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0),
                       glm::vec4(0, 0, 0, 1)};
    texCoord.eyePlaneModelView =
        glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)), glm::vec3(2.0f));
    ReferenceVertex vertex = vertexSeenFrom({3, 5, 7}, {0, 0, 1});
    vertex.objectPosition = {9, 9, 9, 1}; // must not be read
    expectCoord(referenceTexCoord(texCoord, vertex), {1.0, 1.5, 2.0, 1.0});
    // With the identity, the default planes give s = xe, t = ye; the zero q plane leaves q = 1.
    expectCoord(referenceTexCoord(TexCoordDesc{.source = TexCoordSource::EyeLinear}, vertex), {3, 5, 0, 1});
}

TEST(ReferenceTexGen, EyeLinearWithASingularModelViewThrows) {
    TexCoordDesc texCoord{.source = TexCoordSource::EyeLinear};
    texCoord.eyePlaneModelView = glm::mat4(0.0f);
    EXPECT_THROW(referenceTexCoord(texCoord, ReferenceVertex{}), Error);
}

TEST(ReferenceTexGen, SphereMapOfANormalFacingTheEyeIsTheCentre) {
    const TexCoordDesc sphere{.source = TexCoordSource::SphereMap};
    expectCoord(referenceTexCoord(sphere, vertexSeenFrom({0, 0, -5}, {0, 0, 1})), {0.5, 0.5, 0, 1});
}

TEST(ReferenceTexGen, SphereMapOfANormalAt45Degrees) {
    // u = (0,0,-1), n = (1,0,1)/sqrt2: r = (1,0,0), m = 2 sqrt(1 + 1), s = 1/(2 sqrt2) + 1/2.
    const TexCoordDesc sphere{.source = TexCoordSource::SphereMap};
    const double h = 1.0 / std::sqrt(2.0);
    expectCoord(referenceTexCoord(sphere, vertexSeenFrom({0, 0, -3}, {h, 0, h})),
                {0.5 + std::sqrt(2.0) / 4, 0.5, 0, 1});
    expectCoord(referenceTexCoord(sphere, vertexSeenFrom({0, 0, -3}, {0, h, h})),
                {0.5, 0.5 + std::sqrt(2.0) / 4, 0, 1});
}

TEST(ReferenceTexGen, SphereMapIsUndefinedStraightBehind) {
    // A grazing normal reflects the view into r = (0,0,-1), where m = 0.
    const auto coord = referenceTexCoord(TexCoordDesc{.source = TexCoordSource::SphereMap},
                                         vertexSeenFrom({0, 0, -2}, {1, 0, 0}));
    EXPECT_TRUE(std::isnan(coord.s));
}

TEST(ReferenceTexGen, ReflectionMapReflectsTheViewOffTheNormal) {
    const TexCoordDesc reflection{.source = TexCoordSource::ReflectionMap};
    // A view along -z off a normal (0,0,1) comes straight back; the view vector is normalized first.
    expectCoord(referenceTexCoord(reflection, vertexSeenFrom({0, 0, -5}, {0, 0, 1})), {0, 0, 1, 1});
    const double h = 1.0 / std::sqrt(2.0);
    expectCoord(referenceTexCoord(reflection, vertexSeenFrom({0, 0, -5}, {h, 0, h})), {1, 0, 0, 1});
    // A view along +x off a normal (-1,0,0) returns along -x; a view at 45 degrees keeps its z.
    expectCoord(referenceTexCoord(reflection, vertexSeenFrom({2, 0, -2}, {-1, 0, 0})), {-h, 0, -h, 1});
}

TEST(ReferenceTexGen, NormalMapIsTheEyeNormal) {
    expectCoord(referenceTexCoord(TexCoordDesc{.source = TexCoordSource::NormalMap},
                                  vertexSeenFrom({1, 2, -3}, {0.6, 0, 0.8})),
                {0.6, 0, 0.8, 1});
}

// ---- The texture matrix ----------------------------------------------------------------------------------

TEST(ReferenceTextureMatrix, OffsetScaleAndRotation) {
    const glm::mat4 identity(1.0f);
    const glm::dvec2 offset =
        applyTextureMatrix(glm::translate(identity, glm::vec3(0.25f, 0.5f, 0)), {0.125, 0.25, 0, 1});
    EXPECT_NEAR(offset.x, 0.375, 1e-12);
    EXPECT_NEAR(offset.y, 0.75, 1e-12);
    const glm::dvec2 scaled = applyTextureMatrix(glm::scale(identity, glm::vec3(2, 3, 1)), {0.25, 0.5, 0, 1});
    EXPECT_NEAR(scaled.x, 0.5, 1e-12);
    EXPECT_NEAR(scaled.y, 1.5, 1e-12);
    // 90 degrees about the centre (0.5, 0.5): (1, 0.5) is 0.5 right of it and turns to 0.5 above it.
    const glm::mat4 aboutCentre = glm::translate(identity, glm::vec3(0.5f, 0.5f, 0)) *
                                  glm::rotate(identity, glm::radians(90.0f), glm::vec3(0, 0, 1)) *
                                  glm::translate(identity, glm::vec3(-0.5f, -0.5f, 0));
    const glm::dvec2 rotated = applyTextureMatrix(aboutCentre, {1.0, 0.5, 0, 1});
    EXPECT_NEAR(rotated.x, 0.5, 1e-6);
    EXPECT_NEAR(rotated.y, 1.0, 1e-6);
}

TEST(ReferenceTextureMatrix, FromOffsetScaleAndRotation) {
    // Scale (2, 1), then 90 degrees, both about the centre, then the offset: (0.75, 0.5) is (0.25, 0) from
    // the centre, scales to (0.5, 0), turns to (0, 0.5), and lands at (0.5, 1) + (0.25, 0).
    const glm::dvec2 moved =
        applyTextureMatrix(textureMatrixFrom({0.25f, 0.0f}, {2.0f, 1.0f}, 90.0f), {0.75, 0.5, 0, 1});
    EXPECT_NEAR(moved.x, 0.75, 1e-6);
    EXPECT_NEAR(moved.y, 1.0, 1e-6);
    const glm::dvec2 unchanged = applyTextureMatrix(textureMatrixFrom({0, 0}, {1, 1}, 0), {0.3, 0.7, 0, 1});
    EXPECT_NEAR(unchanged.x, 0.3, 1e-12);
    EXPECT_NEAR(unchanged.y, 0.7, 1e-12);
}

TEST(ReferenceTextureMatrix, ProjectiveDivisionByQ) {
    const glm::dvec2 identity = applyTextureMatrix(glm::mat4(1.0f), {0.5, 0.25, 0, 2});
    EXPECT_DOUBLE_EQ(identity.x, 0.25);
    EXPECT_DOUBLE_EQ(identity.y, 0.125);
    // A projector matrix whose bottom row takes q from r: (1, 2, 4, 1) -> (1, 2) / 4.
    glm::mat4 qFromR(1.0f);
    qFromR[2][3] = 1.0f; // column 2 (r), row 3 (q)
    qFromR[3][3] = 0.0f;
    const glm::dvec2 projected = applyTextureMatrix(qFromR, {1, 2, 4, 1});
    EXPECT_DOUBLE_EQ(projected.x, 0.25);
    EXPECT_DOUBLE_EQ(projected.y, 0.5);
}

// ---- Alpha test ------------------------------------------------------------------------------------------

TEST(ReferenceAlphaTest, EveryFunctionBelowAtAndAboveTheReference) {
    using F = CompareFunction;
    struct Case {
        F function;
        const char* name;
        bool below, at, above; // alpha 0.25, 0.5, 0.75 against 0.5
    };
    const Case cases[] = {
        {F::Never, "NEVER", false, false, false},         {F::Less, "LESS", true, false, false},
        {F::Equal, "EQUAL", false, true, false},          {F::LessOrEqual, "LEQUAL", true, true, false},
        {F::Greater, "GREATER", false, false, true},      {F::NotEqual, "NOTEQUAL", true, false, true},
        {F::GreaterOrEqual, "GEQUAL", false, true, true}, {F::Always, "ALWAYS", true, true, true},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const AlphaTest test{.function = c.function, .reference = 0.5f};
        EXPECT_EQ(referenceAlphaTest(test, 0.25), c.below);
        EXPECT_EQ(referenceAlphaTest(test, 0.5), c.at);
        EXPECT_EQ(referenceAlphaTest(test, 0.75), c.above);
    }
}

TEST(ReferenceAlphaTest, TheReferenceIsClampedToZeroOne) {
    EXPECT_TRUE(referenceAlphaTest({.function = CompareFunction::GreaterOrEqual, .reference = 1.5f}, 1.0));
    EXPECT_TRUE(referenceAlphaTest({.function = CompareFunction::LessOrEqual, .reference = -0.5f}, 0.0));
}

} // namespace
} // namespace texgraph
