// The combiners at the edges of their range, in every form and intermediate precision against the reference:
// RGB_SCALE 4 pushing a product past 1 and SUBTRACT going below 0 must clamp to [0, 1] after the stage (GL's
// rule), even where nothing stores the value in 8 bits (the fused shader, RGBA16F and RGBA32F accumulation);
// a later stage that halves or adds shows any missing clamp. And the alpha test with alpha exactly at its
// reference, and one 8-bit step either side, for every compare function.
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "quad_render.hpp"
#include "technique_check.hpp"
#include "texgraph/technique_names.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

constexpr CombineSource kTexture{SourceKind::Texture}, kPrevious{SourceKind::Previous},
    kConstant{SourceKind::Constant};

Stage textured(glm::vec4 a, glm::vec4 b, EnvMode mode) {
    Stage stage;
    stage.texture = checkerSource(8, 2, a, b);
    stage.sampler = SamplerDesc::nearest();
    stage.mode = mode;
    return stage;
}

Stage combining(glm::vec4 a, glm::vec4 b, CombineFunction function, int scale) {
    Stage stage = textured(a, b, EnvMode::Combine);
    stage.combine.rgb = {.function = function, .sources = {kTexture, kPrevious, kConstant}, .scale = scale};
    stage.combine.alpha = {.function = function,
                           .sources = {kTexture, kPrevious, kConstant},
                           .operands = {Operand::SrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha},
                           .scale = scale};
    return stage;
}

// Procedural textures are stored in 8 bits.
float stored(float value) {
    return std::round(value * 255.0f) / 255.0f;
}

// The smallest and largest colour value of the render (alpha aside: GL's ADD mode multiplies alphas).
std::pair<float, float> colourRange(const Image& image) {
    float low = 1e30f, high = -1e30f;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c) {
                low = std::min(low, image.at(x, y, c));
                high = std::max(high, image.at(x, y, c));
            }
    return {low, high};
}

// 0.9 x 0.8 x 4 = 2.88 and 0.6 x 0.7 x 4 = 1.68 clamp to 1; a following MODULATE by 0.5 gives 0.5 (1.44
// or 0.84 without the clamp). The checker's dark squares (0.2 x 0.1 x 4 = 0.08) stay in range.
TEST_F(GpuTest, RgbScale4OverflowClampsAfterTheStage) {
    Technique technique{.name = "rgb-scale-4-overflow"};
    technique.stages = {
        textured({0.9f, 0.6f, 0.9f, 0.8f}, {0.2f, 0.2f, 0.2f, 0.2f}, EnvMode::Replace),
        combining({0.8f, 0.7f, 0.8f, 0.9f}, {0.1f, 0.1f, 0.1f, 0.1f}, CombineFunction::Modulate, 4),
        textured({0.5f, 0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f, 0.5f}, EnvMode::Modulate)};
    const QuadView quad{.size = 16};
    expectFormsMatchReference(engine(), technique.name, technique, quad);

    // Without the second stage's clamp the halved bright squares would be 0.84 and more.
    const Image fused =
        renderTechniqueQuad(engine(), technique, Form::MultiTexture, IntermediatePrecision::Rgba32F, quad);
    const auto [low, high] = colourRange(fused);
    std::cout << "RGB_SCALE 4 then x0.5: values in [" << low << ", " << high << "]\n";
    EXPECT_EQ(countNonFinite(fused), 0u);
    EXPECT_NEAR(high, stored(0.5f), 1e-6f) << "the bright squares clamped to 1 before the halving";
    EXPECT_NEAR(low, stored(0.5f) * 4.0f * stored(0.1f) * stored(0.2f), 1e-6f)
        << "the dark squares are in range and scaled";
}

// 0.2 - 0.9 = -0.7 clamps to 0; a following ADD of 0.5 gives 0.5 (0 without the clamp, after its own).
TEST_F(GpuTest, NegativeSubtractClampsToZeroAfterTheStage) {
    Technique technique{.name = "negative-subtract"};
    technique.stages = {
        textured({0.9f, 0.9f, 0.9f, 0.9f}, {0.3f, 0.3f, 0.3f, 0.3f}, EnvMode::Replace),
        combining({0.2f, 0.2f, 0.2f, 0.2f}, {0.2f, 0.2f, 0.2f, 0.2f}, CombineFunction::Subtract, 1),
        textured({0.5f, 0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f, 0.5f}, EnvMode::Add)};
    const QuadView quad{.size = 16};
    expectFormsMatchReference(engine(), technique.name, technique, quad);

    const Image fused =
        renderTechniqueQuad(engine(), technique, Form::MultiTexture, IntermediatePrecision::Rgba32F, quad);
    const auto [low, high] = colourRange(fused);
    std::cout << "SUBTRACT below 0 then +0.5: values in [" << low << ", " << high << "]\n";
    EXPECT_EQ(countNonFinite(fused), 0u);
    EXPECT_NEAR(low, stored(0.5f), 1e-6f) << "-0.7 clamped to 0 before the ADD";
    EXPECT_NEAR(high, stored(0.5f), 1e-6f) << "0.2 - 0.3 is negative too";
}

// Fraction of the quad's pixels the alpha test kept (the background is cleared to opaque black; kept pixels
// show the texture's red of 0.8).
double keptFraction(const Image& image) {
    std::size_t kept = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            kept += image.at(x, y, 0) > 0.5f ? 1 : 0;
    return static_cast<double>(kept) / (static_cast<double>(image.width) * image.height);
}

// GL compares at the framebuffer's fixed-point alpha: a texel of alpha 128/255 against a reference of
// 128/255 (or 0.5, which is 127.5 steps and rounds to 128) is EQUAL, whatever float rounding does to either.
TEST_F(GpuTest, AlphaExactlyAtTheTestReference) {
    const QuadView quad{.size = 8};
    struct Expected {
        CompareFunction function;
        bool below, at, above; // kept for alpha 127, 128 and 129 (/255) against 128
    };
    const Expected table[] = {{CompareFunction::Never, false, false, false},
                              {CompareFunction::Less, true, false, false},
                              {CompareFunction::Equal, false, true, false},
                              {CompareFunction::LessOrEqual, true, true, false},
                              {CompareFunction::Greater, false, false, true},
                              {CompareFunction::NotEqual, true, false, true},
                              {CompareFunction::GreaterOrEqual, false, true, true},
                              {CompareFunction::Always, true, true, true}};
    for (const float reference : {128.0f / 255.0f, 0.5f})
        for (const Expected& expected : table) {
            const bool keeps[] = {expected.below, expected.at, expected.above};
            for (int step = 0; step < 3; ++step) {
                const float alpha = static_cast<float>(127 + step) / 255.0f;
                Technique technique{.name = "alpha-" + std::to_string(127 + step) + "-" +
                                            std::string(compareFunctionName(expected.function))};
                technique.stages = {
                    textured({0.8f, 0.4f, 0.2f, alpha}, {0.8f, 0.4f, 0.2f, alpha}, EnvMode::Replace)};
                technique.alphaTest = {.function = expected.function, .reference = reference};
                for (const Form form : {Form::MultiTexture, Form::MultiPass}) {
                    const Image image =
                        renderTechniqueQuad(engine(), technique, form, IntermediatePrecision::Rgba16F, quad);
                    EXPECT_EQ(countNonFinite(image), 0u);
                    EXPECT_EQ(keptFraction(image), keeps[step] ? 1.0 : 0.0)
                        << technique.name << " against " << reference << " in " << formName(form);
                }
                const Image referenceImage = referenceTechniqueQuad(technique, quad);
                EXPECT_EQ(keptFraction(referenceImage), keeps[step] ? 1.0 : 0.0)
                    << technique.name << " in the reference";
            }
        }
}

} // namespace
} // namespace texgraph::testing
