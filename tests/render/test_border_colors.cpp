// CLAMP_TO_BORDER on every base format with several border colours, in both forms, against the
// double-precision reference: OpenGL converts the border colour to the texture's base format (ALPHA keeps A;
// LUMINANCE and INTENSITY take R; LUMINANCE_ALPHA takes R and A). The one- and two-channel formats live in
// R8 / R8G8 behind a view swizzle, which the device applies to the border as well, so the engine must hand
// the sampler the border in the stored channels (Texture::borderColorForView).
#include "gpu_test.hpp"
#include "reference/reference_sampling.hpp"
#include "technique_check.hpp"
#include "texgraph/technique_names.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

// Stage 0 gives a varying PREVIOUS; stage 1 REPLACEs with a checker of the format under test sampled over uv
// [-0.5, 1.5], so a ring of border pixels surrounds the texture.
Technique borderTechnique(BaseFormat format, glm::vec4 border) {
    Technique technique = baseFormatTechnique(EnvMode::Replace, format);
    technique.name = "border-" + std::string(baseFormatInfo(format).name);
    Stage& bordered = technique.stages[1];
    bordered.sampler = SamplerDesc::nearest(Wrap::ClampToBorder);
    bordered.sampler.borderColor = {border.r, border.g, border.b, border.a};
    bordered.textureMatrix = textureMatrixFrom({0.0f, 0.0f}, {2.0f, 2.0f}, 0.0f); // uv [0,1] -> [-0.5, 1.5]
    return technique;
}

class BorderColors : public GpuTest, public ::testing::WithParamInterface<BaseFormat> {};

TEST_P(BorderColors, AreConvertedToTheBaseFormatInEveryForm) {
    const BaseFormat format = GetParam();
    const QuadView quad{.size = 32}; // 2 pixels per texel over 16 texels of uv, 4 of them border on each side
    // Colours whose channels all differ (so a channel taken from the wrong place shows), one of Vulkan's
    // built-in borders, and one with alpha 0.
    for (const glm::vec4 border : {glm::vec4(0.2f, 0.4f, 0.6f, 0.8f), glm::vec4(0.9f, 0.1f, 0.5f, 0.3f),
                                   glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), glm::vec4(0.7f, 0.6f, 0.5f, 0.0f)}) {
        const Technique technique = borderTechnique(format, border);
        const std::string name = technique.name + "-" + std::to_string(static_cast<int>(border.r * 10)) +
                                 std::to_string(static_cast<int>(border.a * 10));
        SCOPED_TRACE(name);
        expectFormsMatchReference(engine(), name, technique, quad);
        // The corner pixel lies in the border; its value is GL's conversion, worked out here from the table
        // rather than by the reference: (Cs, As) of the base format with the border as the texel.
        const Image fused = renderTechniqueQuad(engine(), technique, Form::MultiTexture,
                                                IntermediatePrecision::Rgba32F, quad);
        const auto seen = applyBaseFormat(format, {border.r, border.g, border.b, border.a});
        const bool keepsColor = format != BaseFormat::Alpha; // REPLACE on ALPHA keeps PREVIOUS's colour
        const bool hasAlpha = format != BaseFormat::Rgb && format != BaseFormat::Luminance;
        if (keepsColor)
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(fused.at(0, 0, c), seen[static_cast<std::size_t>(c)], 1e-5) << "channel " << c;
        if (hasAlpha) EXPECT_NEAR(fused.at(0, 0, 3), seen[3], 1e-5) << "alpha";
    }
}

INSTANTIATE_TEST_SUITE_P(EveryBaseFormat, BorderColors,
                         ::testing::Values(BaseFormat::Alpha, BaseFormat::Luminance,
                                           BaseFormat::LuminanceAlpha, BaseFormat::Intensity, BaseFormat::Rgb,
                                           BaseFormat::Rgba),
                         [](const auto& info) { return std::string(baseFormatInfo(info.param).name); });

} // namespace
} // namespace texgraph::testing
