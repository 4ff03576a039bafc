// Every COMBINE function, source kind, operand and scale, rendered in both forms at every intermediate
// precision against the double-precision reference.
#include "gpu_test.hpp"
#include "technique_check.hpp"
#include "texgraph/technique_names.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

constexpr CombineSource kTexture{SourceKind::Texture}, kPrevious{SourceKind::Previous},
    kConstant{SourceKind::Constant}, kPrimary{SourceKind::PrimaryColor}, kUnit0{SourceKind::TextureUnit, 0};

Stage textured(TextureSource texture) {
    Stage stage;
    stage.texture = std::move(texture);
    stage.sampler = SamplerDesc::nearest();
    return stage;
}

// Three stages around the function under test: stage 0 puts a varying colour in PREVIOUS; stage 1 applies `f`
// to (TEXTURE, PREVIOUS, CONSTANT) with the given operands; stage 2 applies it again to (TEXTURE0,
// PRIMARY_COLOR, TEXTURE) with the other operands, so every source kind and operand is read somewhere.
Technique combineTechnique(CombineFunction f, int scale, std::array<Operand, 3> rgbOperands) {
    Technique technique;
    technique.name = std::string(combineFunctionName(f)) + "-x" + std::to_string(scale);
    technique.material.diffuse = {0.7f, 0.5f, 0.3f, 0.6f};
    Stage first = textured(checkerSource(8, 2, {0.9f, 0.2f, 0.6f, 0.8f}, {0.3f, 0.8f, 0.4f, 0.35f}));
    first.mode = EnvMode::Modulate;
    const bool dot3 = f == CombineFunction::Dot3Rgb || f == CombineFunction::Dot3Rgba;
    const CombineFunction alphaFunction = dot3 ? CombineFunction::Modulate : f;
    Stage second = textured(checkerSource(8, 4, {0.6f, 0.1f, 0.95f, 0.7f}, {0.15f, 0.55f, 0.35f, 0.2f}));
    second.mode = EnvMode::Combine;
    second.constant = {0.25f, 0.5f, 0.75f, 0.4f};
    second.combine.rgb = {
        .function = f, .sources = {kTexture, kPrevious, kConstant}, .operands = rgbOperands, .scale = scale};
    second.combine.alpha = {.function = alphaFunction,
                            .sources = {kTexture, kPrevious, kConstant},
                            .operands = {Operand::OneMinusSrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha},
                            .scale = scale};
    Stage third = textured(checkerSource(8, 1, {0.45f, 0.65f, 0.85f, 0.55f}, {0.45f, 0.65f, 0.85f, 0.55f}));
    third.mode = EnvMode::Combine;
    third.combine.rgb = {.function = f,
                         .sources = {kUnit0, kPrimary, kTexture},
                         .operands = {rgbOperands[2], rgbOperands[0], rgbOperands[1]},
                         .scale = 1};
    third.combine.alpha = {.function = alphaFunction,
                           .sources = {kPrevious, kPrimary, kUnit0},
                           .operands = {Operand::SrcAlpha, Operand::OneMinusSrcAlpha, Operand::SrcAlpha}};
    technique.stages = {first, second, third};
    return technique;
}

struct CombineCase {
    CombineFunction function;
    int scale;
};

class CombineFunctions : public GpuTest, public ::testing::WithParamInterface<CombineCase> {};

TEST_P(CombineFunctions, MatchTheReferenceInEveryForm) {
    const auto [function, scale] = GetParam();
    const QuadView quad{.size = 16};
    // Plain operands, then their complements and alphas, so all four are used for colour.
    for (const auto& operands :
         {std::array{Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha},
          std::array{Operand::OneMinusSrcColor, Operand::SrcAlpha, Operand::OneMinusSrcAlpha}}) {
        const Technique technique = combineTechnique(function, scale, operands);
        expectFormsMatchReference(engine(), "combine-" + technique.name, technique, quad);
    }
}

std::vector<CombineCase> allCases() {
    std::vector<CombineCase> cases;
    for (auto f : {CombineFunction::Replace, CombineFunction::Modulate, CombineFunction::Add,
                   CombineFunction::AddSigned, CombineFunction::Interpolate, CombineFunction::Subtract,
                   CombineFunction::Dot3Rgb, CombineFunction::Dot3Rgba})
        for (int scale : {1, 2, 4})
            cases.push_back({f, scale});
    return cases;
}

INSTANTIATE_TEST_SUITE_P(AllFunctions, CombineFunctions, ::testing::ValuesIn(allCases()),
                         [](const auto& info) {
                             return std::string(combineFunctionName(info.param.function)) + "_x" +
                                    std::to_string(info.param.scale);
                         });

// DOT3_RGBA with unequal RGB_SCALE and ALPHA_SCALE: the alpha is the dot product at ALPHA_SCALE, not the
// RGB result (OpenGL's ARB_texture_env_dot3; the helper above always sets both scales alike).
TEST_F(GpuTest, Dot3RgbaScalesAlphaByAlphaScaleInEveryForm) {
    for (const auto& [rgbScale, alphaScale] : {std::pair{1, 4}, std::pair{4, 1}}) {
        Technique technique = combineTechnique(CombineFunction::Dot3Rgba, rgbScale,
                                               {Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha});
        technique.name =
            "DOT3_RGBA-rgb-x" + std::to_string(rgbScale) + "-alpha-x" + std::to_string(alphaScale);
        technique.stages.pop_back();
        technique.stages[1].combine.alpha.scale = alphaScale;
        expectFormsMatchReference(engine(), "combine-" + technique.name, technique, QuadView{.size = 16});
    }
}

// A plain MODULATE against PREVIOUS is a blended pass, and the plan says so; DOT3 is not.
TEST_F(GpuTest, PlanExplainsBlendedAndIntermediateStages) {
    Technique technique = combineTechnique(CombineFunction::Modulate, 1,
                                           {Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha});
    technique.stages.pop_back();
    const Plan blended = compile(technique, {.form = Form::MultiPass}, context().capabilities());
    EXPECT_NE(blended.text().find("DST_COLOR"), std::string::npos) << blended.text();
    technique.stages[1].combine.rgb.function = CombineFunction::Dot3Rgb;
    const Plan dot3 = compile(technique, {.form = Form::MultiPass}, context().capabilities());
    EXPECT_NE(dot3.text().find("scratch"), std::string::npos) << dot3.text();
    EXPECT_NE(dot3.text().find("DOT3_RGB"), std::string::npos) << dot3.text();
}

} // namespace
} // namespace texgraph::testing
