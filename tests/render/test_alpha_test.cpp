// The eight alpha-test functions, and the technique's blending over what the target holds, in both forms
// against the reference (a discarded fragment leaves the clear colour).
#include "gpu_test.hpp"
#include "technique_check.hpp"
#include "texgraph/technique_names.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

class AlphaTests : public GpuTest, public ::testing::WithParamInterface<CompareFunction> {};

TEST_P(AlphaTests, DiscardExactlyWhereTheReferenceDoes) {
    Technique technique;
    technique.name = std::string("alpha-") + std::string(compareFunctionName(GetParam()));
    Stage stage;
    // Alphas 0.2 and 200/255; the reference 200/255 makes EQUAL and NOTEQUAL meaningful (exact in 8 bits).
    stage.texture = checkerSource(8, 2, {0.9f, 0.5f, 0.1f, 0.2f}, {0.1f, 0.6f, 0.9f, 200.0f / 255.0f});
    stage.sampler = SamplerDesc::nearest();
    stage.mode = EnvMode::Replace;
    technique.stages = {stage};
    technique.alphaTest = {.function = GetParam(), .reference = 200.0f / 255.0f};
    expectFormsMatchReference(context(), shaders(), technique.name, technique, {.size = 16});
}

INSTANTIATE_TEST_SUITE_P(AllFunctions, AlphaTests,
                         ::testing::Values(CompareFunction::Never, CompareFunction::Less,
                                           CompareFunction::Equal, CompareFunction::LessOrEqual,
                                           CompareFunction::Greater, CompareFunction::NotEqual,
                                           CompareFunction::GreaterOrEqual, CompareFunction::Always),
                         [](const auto& info) { return std::string(compareFunctionName(info.param)); });

} // namespace
} // namespace texgraph::testing

namespace texgraph::testing {
namespace {

class PrimaryColors : public GpuTest, public ::testing::WithParamInterface<PrimaryColor> {};

// The primary colour that stage 0 modulates: vertex colour, material, or the material lit per vertex or per
// pixel (Blinn-Phong under the frame's light), against the reference's own lighting.
TEST_P(PrimaryColors, MatchTheReference) {
    Technique technique;
    technique.name = std::string("primary-") + std::string(primaryColorName(GetParam()));
    technique.primary = GetParam();
    technique.material = {
        .diffuse = {0.8f, 0.6f, 0.4f, 0.9f}, .specular = {0.5f, 0.5f, 0.5f}, .shininess = 8.0f};
    Stage stage;
    stage.texture = checkerSource(8, 2, {0.9f, 0.9f, 0.9f, 1.0f}, {0.5f, 0.7f, 0.9f, 1.0f});
    stage.sampler = SamplerDesc::nearest();
    stage.mode = EnvMode::Modulate;
    technique.stages = {stage};
    FormBounds bounds;
    bounds.fused = bounds.multipass32 = 0.5; // pow() and normalize() in float on the device
    expectFormsMatchReference(context(), shaders(), technique.name, technique, {.size = 16}, bounds);
}

INSTANTIATE_TEST_SUITE_P(All, PrimaryColors,
                         ::testing::Values(PrimaryColor::VertexColor, PrimaryColor::Material,
                                           PrimaryColor::LightingPerVertex, PrimaryColor::LightingPerPixel),
                         [](const auto& info) { return std::string(primaryColorName(info.param)); });

} // namespace
} // namespace texgraph::testing

namespace texgraph::testing {
namespace {

// The technique's own blending over what the target holds (the clear colour here), in both forms.
TEST_F(GpuTest, TechniqueBlendingOverTheTarget) {
    Technique technique;
    technique.name = "blended";
    technique.blending = {
        .enable = true, .source = BlendFactor::SrcAlpha, .destination = BlendFactor::OneMinusSrcAlpha};
    Stage stage;
    stage.texture = checkerSource(8, 2, {0.9f, 0.5f, 0.1f, 0.25f}, {0.1f, 0.6f, 0.9f, 0.75f});
    stage.sampler = SamplerDesc::nearest();
    stage.mode = EnvMode::Replace;
    technique.stages = {stage};
    expectFormsMatchReference(context(), shaders(), "blending-src-alpha", technique, {.size = 16});
    technique.blending = {.enable = true, .source = BlendFactor::One, .destination = BlendFactor::One};
    expectFormsMatchReference(context(), shaders(), "blending-additive", technique, {.size = 16});
    // glBlendColor: the technique's own constant, distinct per channel so a swapped channel shows.
    technique.blending = {.enable = true,
                          .source = BlendFactor::ConstantColor,
                          .destination = BlendFactor::OneMinusConstantColor,
                          .constant = {0.25f, 0.5f, 0.75f, 0.4f}};
    expectFormsMatchReference(context(), shaders(), "blending-constant", technique, {.size = 16});
}

} // namespace
} // namespace texgraph::testing
