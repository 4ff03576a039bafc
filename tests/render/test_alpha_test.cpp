// The eight alpha-test functions at the reference and one 8-bit step either side of it, a FOLIAGE tree cut
// out by the alpha test (with plain and coverage-preserving mips), and the technique's blending over what the
// target holds, in both forms against the reference (a discarded fragment leaves the clear colour).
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
    expectFormsMatchReference(engine(), technique.name, technique, {.size = 16});
}

// Alphas one 8-bit step below and above the reference (199/255 and 201/255 against 200/255): with the test
// above, each function is checked below, at and above its reference, where an off-by-one step would show.
TEST_P(AlphaTests, DiscardOneStepEitherSideOfTheReference) {
    Technique technique;
    technique.name = std::string("alpha-step-") + std::string(compareFunctionName(GetParam()));
    Stage stage;
    stage.texture =
        checkerSource(8, 2, {0.9f, 0.5f, 0.1f, 199.0f / 255.0f}, {0.1f, 0.6f, 0.9f, 201.0f / 255.0f});
    stage.sampler = SamplerDesc::nearest();
    stage.mode = EnvMode::Replace;
    technique.stages = {stage};
    technique.alphaTest = {.function = GetParam(), .reference = 200.0f / 255.0f};
    expectFormsMatchReference(engine(), technique.name, technique, {.size = 16});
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

// The lecture's tree on a quad: a FOLIAGE texture (alpha 1 on the tree, 0 around it) cut out by GREATER 0.5.
// Nearest sampling at texel centres, so every pixel's alpha is a texel's and the comparison is exact: level 0
// at 1:1, then a 128-texel tree on 32 pixels (level 2) with plain and with coverage-preserving mips, whose
// scaled alphas must survive the upload and the test exactly as the reference's chain says.
TEST_F(GpuTest, TreeCutOutByTheAlphaTestMatchesTheReference) {
    Technique technique;
    technique.name = "tree";
    Stage stage;
    stage.texture.procedural = {.kind = ProceduralKind::Foliage,
                                .size = 128,
                                .cells = 8,
                                .colorA = {0.25f, 0.55f, 0.2f, 1.0f},
                                .colorB = {0.4f, 0.26f, 0.13f, 1.0f},
                                .seed = 3};
    stage.texture.colorSpace = ColorSpace::Linear; // the alpha is under test, not the device's sRGB decode
    stage.sampler = SamplerDesc::nearest(Wrap::ClampToEdge);
    stage.mode = EnvMode::Replace;
    technique.stages = {stage};
    technique.alphaTest = {.function = CompareFunction::Greater, .reference = 0.5f};
    technique.stages[0].sampler.mipMode = MipMode::None;
    expectFormsMatchReference(engine(), "tree-level0", technique, {.size = 128});
    technique.stages[0].sampler.mipMode = MipMode::Nearest;
    expectFormsMatchReference(engine(), "tree-plain-mips", technique, {.size = 32});
    technique.stages[0].texture.mipOptions = {.alpha = MipAlpha::PreserveCoverage, .coverageCutoff = 0.5f};
    expectFormsMatchReference(engine(), "tree-coverage-mips", technique, {.size = 32});
}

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
    expectFormsMatchReference(engine(), technique.name, technique, {.size = 16}, bounds);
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
    expectFormsMatchReference(engine(), "blending-src-alpha", technique, {.size = 16});
    technique.blending = {.enable = true, .source = BlendFactor::One, .destination = BlendFactor::One};
    expectFormsMatchReference(engine(), "blending-additive", technique, {.size = 16});
    // glBlendColor: the technique's own constant, distinct per channel so a swapped channel shows.
    technique.blending = {.enable = true,
                          .source = BlendFactor::ConstantColor,
                          .destination = BlendFactor::OneMinusConstantColor,
                          .constant = {0.25f, 0.5f, 0.75f, 0.4f}};
    expectFormsMatchReference(engine(), "blending-constant", technique, {.size = 16});
}

} // namespace
} // namespace texgraph::testing
