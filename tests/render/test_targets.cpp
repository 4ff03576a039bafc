// Offscreen targets: every colour format clears and reads back the value it should hold; 4x MSAA resolves;
// cube targets render and read back each face separately.
#include "gpu_test.hpp"
#include "quad_render.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/textured_renderer.hpp"
#include "texgraph/mesh.hpp"
#include "texgraph/procedural.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

void clearTarget(const Context& context, const RenderTarget& target, std::uint32_t layer,
                 std::array<float, 4> color) {
    context.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        target.beginRendering(cmd, layer, color);
        target.endRendering(cmd, layer);
    });
}

struct FormatCase {
    TargetFormat format;
    Precision precision;
    ColorSpace colorSpace;
    float expectedRed;   // what the stored value of 0.25 linear reads back as
    float expectedAlpha; // 0.75, quantized to the format (never sRGB-encoded)
    float tolerance;
};

std::string formatCaseName(const ::testing::TestParamInfo<FormatCase>& info) {
    constexpr const char* names[] = {"Rgba8Unorm", "Rgba8Srgb", "Rgba16F", "Rgba32F"};
    return names[static_cast<int>(info.param.format)];
}

class TargetFormats : public GpuTest, public ::testing::WithParamInterface<FormatCase> {};

TEST_P(TargetFormats, ClearReadsBackExactly) {
    const auto param = GetParam();
    for (std::uint32_t samples : {1u, 4u}) {
        const RenderTarget target(context(),
                                  {.width = 8, .height = 4, .format = param.format, .samples = samples});
        clearTarget(context(), target, 0, {0.25f, 0.5f, 1.0f, 0.75f});
        const Image image = readback(context(), target);
        EXPECT_EQ(image.width, 8);
        EXPECT_EQ(image.height, 4);
        EXPECT_EQ(image.channels, 4);
        EXPECT_EQ(image.precision, param.precision);
        EXPECT_EQ(image.colorSpace, param.colorSpace);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 8; ++x) {
                EXPECT_NEAR(image.at(x, y, 0), param.expectedRed, param.tolerance) << samples << " samples";
                EXPECT_NEAR(image.at(x, y, 2), 1.0f, param.tolerance);
                EXPECT_NEAR(image.at(x, y, 3), param.expectedAlpha, param.tolerance);
            }
    }
}

INSTANTIATE_TEST_SUITE_P(
    AllFormats, TargetFormats,
    ::testing::Values(
        FormatCase{TargetFormat::Rgba8Unorm, Precision::U8, ColorSpace::Linear, 64.0f / 255, 191.0f / 255,
                   1e-6f},
        // SRGB stores the encoded value: linearToSrgb(0.25) = 0.537 -> 137/255.
        FormatCase{TargetFormat::Rgba8Srgb, Precision::U8, ColorSpace::Srgb, 137.0f / 255, 191.0f / 255,
                   1e-6f},
        FormatCase{TargetFormat::Rgba16F, Precision::F16, ColorSpace::Linear, 0.25f, 0.75f, 0.0f},
        FormatCase{TargetFormat::Rgba32F, Precision::F32, ColorSpace::Linear, 0.25f, 0.75f, 0.0f}),
    formatCaseName);

// A white quad edge-on over black: with 4 samples, pixels the edge crosses resolve to fractions of white.
TEST_F(GpuTest, MsaaResolvesPartialCoverage) {
    const Image white = makeChecker(4, 1, {1, 1, 1, 1}, {1, 1, 1, 1});
    const Texture texture = Texture::create2D(context(), white, {.mipmaps = false});
    const GpuMesh plane(context(), makePlane(1.0f, {0, 0}, {1, 1}));
    TexturedRenderer renderer = engine().texturedRenderer();
    for (std::uint32_t samples : {1u, 4u}) {
        const RenderTarget target(context(), {.width = 32,
                                              .height = 32,
                                              .format = TargetFormat::Rgba8Unorm,
                                              .depth = false,
                                              .samples = samples});
        // Rotated 30 degrees so its edges cross pixels at many offsets.
        const TexturedDraw draw{
            .mesh = &plane,
            .texture = &texture,
            .sampler = SamplerDesc::nearest(),
            .model = glm::scale(glm::rotate(glm::mat4(1.0f), 0.5236f, {0, 0, 1}), {0.6f, 0.6f, 1}),
            .lit = false};
        const TexturedScene scene{.camera = Camera::orthographicOverSquare()};
        renderer.render(target, scene, std::span(&draw, 1));
        const Image image = readback(context(), target);
        int partial = 0, full = 0;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) {
                const float v = image.at(x, y, 0);
                if (v > 0.99f)
                    ++full;
                else if (v > 0.01f)
                    ++partial;
            }
        EXPECT_GT(full, 100) << samples << " samples";
        if (samples == 1)
            EXPECT_EQ(partial, 0) << "without MSAA every pixel is in or out";
        else
            EXPECT_GT(partial, 20) << "4x MSAA leaves fractional coverage along the edges";
    }
}

TEST_F(GpuTest, CubeTargetRendersEachFaceSeparately) {
    const RenderTarget cube(
        context(), {.width = 16, .height = 16, .format = TargetFormat::Rgba16F, .depth = true, .cube = true});
    EXPECT_EQ(cube.layerCount(), 6u);
    for (std::uint32_t face = 0; face < 6; ++face)
        clearTarget(context(), cube, face, {0.1f * static_cast<float>(face + 1), 0.0f, 1.0f, 1.0f});
    for (std::uint32_t face = 0; face < 6; ++face) {
        const Image image = readback(context(), cube, face);
        EXPECT_NEAR(image.at(7, 7, 0), 0.1f * static_cast<float>(face + 1), 1e-3) << "face " << face;
    }
    EXPECT_THROW(RenderTarget(context(), {.width = 16, .height = 8, .cube = true}), Error);
}

TEST_F(GpuTest, TargetRejectsUnsupportedSampleCounts) {
    EXPECT_THROW(RenderTarget(context(), {.width = 8, .height = 8, .samples = 2}), Error);
    EXPECT_THROW(RenderTarget(context(), {.width = 0, .height = 8}), Error);
}

} // namespace
} // namespace texgraph::testing
