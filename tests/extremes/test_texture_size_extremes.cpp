// Textures at the ends of the size range: a 1 x 1 texture, which every filter, wrap mode and level must read
// as its one texel, and a 16384 x 1 texture (Vulkan's minimum maxImageDimension2D, and lavapipe's limit),
// whose mip chain has 15 levels of height 1. Each render is judged against the range the double-precision
// reference allows for the device's filtering precision, with no NaN or infinite value.
#include "filter_bounds.hpp"
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "quad_render.hpp"
#include "texgraph/mipmap.hpp"

#include <array>
#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

SamplerDesc trilinear(Wrap wrap) {
    return {.magFilter = Filter::Linear,
            .minFilter = Filter::Linear,
            .mipMode = MipMode::Linear,
            .wrapU = wrap,
            .wrapV = wrap,
            .wrapW = wrap};
}

// The exact reference: each pixel centre sampled at the level its (axis-aligned) footprint gives.
Image exactQuad(std::span<const Image> levels, const SamplerDesc& sampler, const QuadRender& quad) {
    Image exact(static_cast<int>(quad.size), static_cast<int>(quad.size), 4, ColorSpace::Linear,
                Precision::F32);
    const double du = static_cast<double>(quad.uvMax.x - quad.uvMin.x) / quad.size;
    const double dv = static_cast<double>(quad.uvMax.y - quad.uvMin.y) / quad.size;
    const double lod = referenceLod(du, 0.0, 0.0, dv, levels[0].width, levels[0].height);
    for (int y = 0; y < exact.height; ++y)
        for (int x = 0; x < exact.width; ++x) {
            const auto uv = quadPixelUv(quad, x, y);
            const auto value = sampleReferenceMip(levels, sampler, uv.x, uv.y, lod);
            for (int c = 0; c < 4; ++c)
                exact.at(x, y, c) = static_cast<float>(value[static_cast<std::size_t>(c)]);
        }
    return exact;
}

void expectMatches(Engine& engine, const std::string& name, std::span<const Image> levels,
                   const SamplerDesc& sampler, const QuadRender& quad) {
    const Context& context = engine.context();
    const Texture texture = Texture::create2DFromLevels(context, levels, {.name = name});
    const Image actual = renderTexturedQuad(engine, texture, sampler, quad);
    EXPECT_EQ(countNonFinite(actual), 0u) << name;
    // Footprints here are axis-aligned, where every approximation of rho the specification allows is exact.
    const auto range = referenceQuadRange(levels, sampler, quad, filterPrecisionOf(context), 1e-4);
    expectWithinRange(name, actual, range, exactQuad(levels, sampler, quad), kLinearRgba8FilterThreshold);
}

TEST_F(GpuTest, OneByOneTextureReadsItsTexelEverywhere) {
    Image texel(1, 1, 4, ColorSpace::Linear, Precision::U8);
    for (int c = 0; c < 4; ++c)
        texel.at(0, 0, c) = std::array{204.0f, 77.0f, 153.0f, 102.0f}[static_cast<std::size_t>(c)] / 255.0f;
    const auto levels = generateMipChain(texel);
    ASSERT_EQ(levels.size(), 1u) << "a 1 x 1 texture is its whole chain";
    for (const Wrap wrap : {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge})
        for (const bool minify : {false, true}) {
            // Magnified over [-3, 5] or minified over [-300, 500]: far outside the texel both ways.
            const float reach = minify ? 100.0f : 1.0f;
            const QuadRender quad{
                .uvMin = glm::vec2(-3.0f * reach), .uvMax = glm::vec2(5.0f * reach), .size = 16};
            const std::string name =
                std::string("1x1-") + std::string(wrapName(wrap)) + (minify ? "-min" : "-mag");
            expectMatches(engine(), name, levels, trilinear(wrap), quad);
            // Every weight of every filter falls on the one texel: the 8-bit output is that texel exactly.
            const Texture texture = Texture::create2DFromLevels(context(), levels, {.name = name});
            const Image actual = renderTexturedQuad(engine(), texture, trilinear(wrap), quad);
            for (int y = 0; y < actual.height; ++y)
                for (int x = 0; x < actual.width; ++x)
                    for (int c = 0; c < 4; ++c)
                        ASSERT_NEAR(actual.at(x, y, c), texel.at(0, 0, c), 1e-6f)
                            << name << " at " << x << "," << y;
        }
}

TEST_F(GpuTest, SixteenThousandTexelWideTextureAndItsChain) {
    const auto limit = context().physicalDevice().getProperties().limits.maxImageDimension2D;
    if (limit < 16384) GTEST_SKIP() << "the device's maxImageDimension2D is " << limit;
    // A value per texel that differs from its neighbours' (a hash), so a wrong texel or level shows.
    Image wide(16384, 1, 4, ColorSpace::Linear, Precision::U8);
    for (int x = 0; x < wide.width; ++x) {
        const auto hash = static_cast<std::uint32_t>(x) * 2654435761u;
        wide.at(x, 0, 0) = static_cast<float>((hash >> 8) & 255u) / 255.0f;
        wide.at(x, 0, 1) = static_cast<float>(x) / 16383.0f;
        wide.at(x, 0, 2) = static_cast<float>((hash >> 20) & 255u) / 255.0f;
        wide.at(x, 0, 3) = 1.0f;
    }
    const auto levels = generateMipChain(wide);
    ASSERT_EQ(levels.size(), 15u) << "16384 x 1 halves to 1 x 1 in 14 steps";
    EXPECT_EQ(levels.back().width, 1);
    EXPECT_EQ(levels.back().height, 1);
    // The whole width over 64 pixels: 256 texels a pixel, level 8 (64 x 1).
    expectMatches(engine(), "16384x1-minified", levels, trilinear(Wrap::Repeat),
                  {.uvMin = {0.0f, 0.0f}, .uvMax = {1.0f, 1.0f}, .size = 64});
    // 32 texels from the middle over 64 pixels: level 0 magnified, 2 pixels a texel.
    const float start = 8192.0f / 16384.0f;
    expectMatches(engine(), "16384x1-magnified", levels, trilinear(Wrap::ClampToEdge),
                  {.uvMin = {start, 0.0f}, .uvMax = {start + 32.0f / 16384.0f, 1.0f}, .size = 64});
}

} // namespace
} // namespace texgraph::testing
