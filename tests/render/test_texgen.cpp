// Texture-coordinate generation (every mode, per vertex and per pixel), the texture matrix (offset, scale,
// rotation, projective q), the sampler-limit split and variant caching, against the reference.
#include "golden.hpp"
#include "gpu_test.hpp"
#include "technique_check.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/technique_names.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

Technique singleStage(const std::string& name, Stage stage) {
    Technique technique;
    technique.name = name;
    stage.mode = EnvMode::Replace;
    technique.stages = {stage};
    return technique;
}

Stage checkerStage() {
    Stage stage;
    stage.texture = checkerSource(16, 4, {0.95f, 0.3f, 0.1f, 1.0f}, {0.1f, 0.4f, 0.9f, 1.0f});
    stage.sampler = SamplerDesc::nearest(Wrap::Repeat);
    return stage;
}

struct TexGenCase {
    TexCoordSource source;
    Evaluation evaluation;
};

class TexGen : public GpuTest, public ::testing::WithParamInterface<TexGenCase> {};

TEST_P(TexGen, MatchesTheReference) {
    const auto [source, evaluation] = GetParam();
    Stage stage = checkerStage();
    stage.texCoord.source = source;
    stage.texCoord.evaluation = evaluation;
    // Planes that map the quad's [-1,1] square (object) or its eye-space image onto [0,1] and beyond.
    stage.texCoord.planes = {glm::vec4(0.75f, 0.1f, 0.0f, 0.5f), glm::vec4(-0.1f, 0.75f, 0.0f, 0.5f),
                             glm::vec4(0.0f), glm::vec4(0.0f)};
    stage.texCoord.eyePlaneModelView = glm::translate(glm::mat4(1.0f), {0.2f, -0.3f, -5.0f});
    // Reflection and normal vectors lie in [-1,1]: scale and offset them into the texture.
    if (source == TexCoordSource::ReflectionMap || source == TexCoordSource::NormalMap)
        stage.textureMatrix = textureMatrixFrom({0.0f, 0.0f}, {4.0f, 4.0f}, 0.0f);
    // Seen orthographically the flat quad covers only s, t in [0.45, 0.55] of the sphere map: magnify it.
    if (source == TexCoordSource::SphereMap)
        stage.textureMatrix = textureMatrixFrom({0.0f, 0.0f}, {16.0f, 16.0f}, 0.0f);
    const Technique technique = singleStage(
        std::string(texCoordSourceName(source)) + "-" + std::string(evaluationName(evaluation)), stage);
    // Nonlinear modes put a few pixel centres within float rounding of a texel edge: allow 2 % of pixels to
    // read the neighbouring texel, and nothing else.
    FormBounds bounds;
    bounds.fraction = 0.02;
    bounds.hardFail = 255.0;
    expectFormsMatchReference(engine(), "texgen-" + technique.name, technique, {.size = 32}, bounds);
}

std::vector<TexGenCase> texGenCases() {
    std::vector<TexGenCase> cases;
    for (auto source : {TexCoordSource::ObjectLinear, TexCoordSource::EyeLinear, TexCoordSource::SphereMap,
                        TexCoordSource::ReflectionMap, TexCoordSource::NormalMap})
        for (auto evaluation : {Evaluation::PerVertex, Evaluation::PerPixel})
            cases.push_back({source, evaluation});
    return cases;
}

INSTANTIATE_TEST_SUITE_P(AllModes, TexGen, ::testing::ValuesIn(texGenCases()), [](const auto& info) {
    return std::string(texCoordSourceName(info.param.source)) + "_" +
           std::string(evaluationName(info.param.evaluation));
});

TEST_F(GpuTest, TextureMatrixOffsetScaleRotationAndProjection) {
    Stage stage = checkerStage();
    stage.textureMatrix = textureMatrixFrom({0.13f, -0.21f}, {1.7f, 0.8f}, 30.0f);
    FormBounds bounds;
    bounds.fraction = 0.02;
    bounds.hardFail = 255.0;
    expectFormsMatchReference(engine(), "texmatrix-transform", singleStage("transform", stage), {.size = 32},
                              bounds);
    // A projective matrix: q = 1 + 0.5 s, so the checker shrinks towards +s.
    glm::mat4 projective(1.0f);
    projective[0][3] = 0.5f;
    stage.textureMatrix = projective;
    expectFormsMatchReference(engine(), "texmatrix-projective", singleStage("projective", stage),
                              {.size = 32}, bounds);
}

// Four units with a device limit of two: the fused form splits into runs and says so, and still matches.
TEST_F(GpuTest, SamplerLimitSplitsTheFusedForm) {
    Technique technique;
    technique.name = "four-units";
    for (int i = 0; i < 4; ++i) {
        Stage stage;
        stage.texture = checkerSource(8, 2 << (i % 2), {0.9f - 0.2f * i, 0.5f, 0.2f + 0.2f * i, 1.0f},
                                      {0.2f, 0.3f + 0.1f * i, 0.9f, 0.6f});
        stage.sampler = SamplerDesc::nearest();
        stage.mode = i == 0 ? EnvMode::Replace : (i % 2 ? EnvMode::Modulate : EnvMode::Add);
        technique.stages.push_back(stage);
    }
    const Plan plan =
        compile(technique, {.form = Form::MultiTexture, .maxSamplers = 2}, context().capabilities());
    EXPECT_GE(plan.passes.size(), 3u) << plan.text();
    EXPECT_NE(plan.text().find("exceed the device limit"), std::string::npos) << plan.text();
    const QuadView quad{.size = 16};
    const GpuMesh plane(context(), makePlane(1.0f, quad.uvMin, quad.uvMax));
    TechniqueRenderer renderer = engine().techniqueRenderer();
    const RenderTarget target(context(), {.width = 16, .height = 16, .format = TargetFormat::Rgba32F});
    const TechniqueDraw draw{.mesh = &plane};
    renderer.render(plan, technique, std::span(&draw, 1), {.camera = Camera::orthographicOverSquare()},
                    target);
    // Runs store PREVIOUS in the RGBA16F accumulation between them.
    expectWithinBounds("split-four-units", readback(context(), target),
                       referenceTechniqueQuad(technique, quad), 0.6);
}

// Variants are keyed by what the shaders do, not by values: new constants and matrices reuse the compiled
// variant. The identity texture matrix is the exception: it is generated away, so it is a variant of its own.
TEST_F(GpuTest, VariantsAreCompiledOncePerStructure) {
    Technique technique = singleStage("variants", checkerStage());
    technique.stages[0].textureMatrix = textureMatrixFrom({0.25f, 0.0f}, {1.0f, 1.0f}, 0.0f);
    const QuadView quad{.size = 8};
    const GpuMesh plane(context(), makePlane(1.0f, quad.uvMin, quad.uvMax));
    TechniqueRenderer renderer = engine().techniqueRenderer();
    const RenderTarget target(context(), {.width = 8, .height = 8, .format = TargetFormat::Rgba32F});
    const TechniqueDraw draw{.mesh = &plane};
    const Plan plan = compile(technique, {}, context().capabilities());
    const auto render = [&](const Plan& p) {
        renderer.render(p, technique, std::span(&draw, 1), {.camera = Camera::orthographicOverSquare()}, target);
    };
    render(plan);
    EXPECT_EQ(renderer.variantCount(), 1u);
    technique.stages[0].constant = {0.5f, 0.5f, 0.5f, 0.5f};
    technique.stages[0].textureMatrix = textureMatrixFrom({0.5f, 0.0f}, {2.0f, 2.0f}, 10.0f);
    render(plan);
    EXPECT_EQ(renderer.variantCount(), 1u);
    technique.stages[0].textureMatrix = glm::mat4(1.0f);
    render(plan);
    EXPECT_EQ(renderer.variantCount(), 2u);
    technique.stages[0].texCoord.source = TexCoordSource::SphereMap;
    render(compile(technique, {}, context().capabilities()));
    EXPECT_EQ(renderer.variantCount(), 3u);
}

// Vulkan decodes sRGB texels before filtering, and uses the border colour as given (linear): a bilinear,
// border-clamped sRGB texture checks that the reference does both in that order.
TEST_F(GpuTest, SrgbTexturesAreDecodedBeforeFilteringAndBordersAreLinear) {
    Stage stage = checkerStage();
    stage.texture.colorSpace = ColorSpace::Srgb;
    stage.texture.procedural.colorB = {0.45f, 0.45f, 0.45f, 1.0f};
    stage.sampler = SamplerDesc::bilinear(Wrap::ClampToBorder);
    stage.sampler.borderColor = {1.0f, 0.25f, 0.0f, 1.0f};
    stage.textureMatrix = textureMatrixFrom({0.0f, 0.0f}, {1.5f, 1.5f}, 0.0f); // shows the border around it
    FormBounds bounds;
    // Bilinear weights are 8-bit on lavapipe (about 1.7/255 at most), and sRGB decoding is within 0.33/255.
    bounds.fused = bounds.multipass32 = bounds.multipass16 = 2.5;
    expectFormsMatchReference(engine(), "srgb-bilinear-border", singleStage("srgb", stage), {.size = 32},
                              bounds);
}

TEST_F(GpuTest, MissingTextureFileNamesIt) {
    Stage stage = checkerStage();
    stage.texture.kind = TextureSource::Kind::File;
    stage.texture.path = "no-such-texture.png";
    const Technique technique = singleStage("missing", stage);
    try {
        renderTechniqueQuad(engine(), technique, Form::MultiTexture, IntermediatePrecision::Rgba16F,
                            {.size = 8});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no-such-texture.png"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace texgraph::testing
