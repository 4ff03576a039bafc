// Every wrap mode, sampled by the GPU at texture coordinates far outside [0,1], against the double-precision
// CPU reference (reference/reference_sampling.hpp).
#include "filter_bounds.hpp"
#include "golden.hpp"
#include "gpu_test.hpp"
#include "quad_render.hpp"
#include "reference/reference_sampling.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

// A 4x4 image whose every texel differs, so a wrong texel is always a visible error.
Image distinctTexels() {
    Image image(4, 4, 4, ColorSpace::Linear, Precision::U8);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            image.at(x, y, 0) = static_cast<float>(10 + 60 * x) / 255.0f;
            image.at(x, y, 1) = static_cast<float>(10 + 60 * y) / 255.0f;
            image.at(x, y, 2) = static_cast<float>(128 + x + 4 * y) / 255.0f;
            image.at(x, y, 3) = 1.0f;
        }
    return image;
}

Image referenceQuad(const Image& image, const SamplerDesc& sampler, const QuadRender& quad) {
    Image expected(static_cast<int>(quad.size), static_cast<int>(quad.size), 4, ColorSpace::Linear,
                   Precision::U8);
    for (int y = 0; y < expected.height; ++y)
        for (int x = 0; x < expected.width; ++x) {
            const auto uv = quadPixelUv(quad, x, y);
            const auto value = sampleReference(image, sampler, uv.x, uv.y);
            for (int c = 0; c < 4; ++c)
                expected.at(x, y, c) = static_cast<float>(value[static_cast<std::size_t>(c)]);
        }
    quantizeToPrecision(expected);
    return expected;
}

struct WrapCase {
    Wrap wrap;
    Filter filter;
};

class WrapModes : public GpuTest, public ::testing::WithParamInterface<WrapCase> {};

TEST_P(WrapModes, MatchReferenceOutsideUnitSquare) {
    const auto [wrap, filter] = GetParam();
    const Image image = distinctTexels();
    const Texture texture =
        Texture::create2D(context(), image, {.mipmaps = false, .name = "distinct texels"});
    SamplerDesc sampler{.magFilter = filter,
                        .minFilter = filter,
                        .mipMode = MipMode::None,
                        .wrapU = wrap,
                        .wrapV = wrap,
                        .wrapW = wrap,
                        .borderColor = {0.2f, 0.4f, 0.6f, 0.8f}}; // not one of Vulkan's built-in borders
    // uv in [-2, 3]: five periods, pixel centres never on a texel edge (8 pixels per texel).
    const QuadRender quad{.uvMin = {-2.0f, -2.0f}, .uvMax = {3.0f, 3.0f}, .size = 160};
    const Image actual = renderTexturedQuad(engine(), texture, sampler, quad);
    const Image expected = referenceQuad(image, sampler, quad);
    const std::string name =
        std::string("wrap-") + std::string(wrapName(wrap)) + "-" + std::string(filterName(filter));
    // Nearest is exact. Bilinear: within the range the device's subTexelPrecisionBits allow, widened by the
    // conformance suite's 2^-6 threshold for linear RGBA8 (which also covers the target's rounding).
    if (filter == Filter::Nearest) {
        expectWithinBounds(name, actual, expected, 0.0);
    } else {
        const auto range = referenceQuadRange(std::span(&image, 1), sampler, quad, filterPrecisionOf(context()), 0.0);
        expectWithinRange(name, actual, range, expected, kLinearRgba8FilterThreshold);
    }

    // Spot check worked out by hand, independent of the reference code: pixel 57 has u = -2 + 57.5/32 =
    // -0.203, texel index floor(-0.8125) = -1, which REPEAT maps to 3, MIRRORED_REPEAT and CLAMP_TO_EDGE to
    // 0, and CLAMP_TO_BORDER to the border colour.
    if (filter == Filter::Nearest) {
        const float red = actual.at(57, 20, 0), alpha = actual.at(57, 20, 3);
        switch (wrap) {
        case Wrap::Repeat:
            EXPECT_NEAR(red, image.at(3, 0, 0), 0.5f / 255);
            break;
        case Wrap::MirroredRepeat:
        case Wrap::ClampToEdge:
            EXPECT_NEAR(red, image.at(0, 0, 0), 0.5f / 255);
            break;
        case Wrap::ClampToBorder:
            EXPECT_NEAR(red, 0.2f, 0.5f / 255);
            EXPECT_NEAR(alpha, 0.8f, 0.5f / 255);
            break;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(AllModes, WrapModes,
                         ::testing::Values(WrapCase{Wrap::Repeat, Filter::Nearest},
                                           WrapCase{Wrap::MirroredRepeat, Filter::Nearest},
                                           WrapCase{Wrap::ClampToEdge, Filter::Nearest},
                                           WrapCase{Wrap::ClampToBorder, Filter::Nearest},
                                           WrapCase{Wrap::Repeat, Filter::Linear},
                                           WrapCase{Wrap::MirroredRepeat, Filter::Linear},
                                           WrapCase{Wrap::ClampToEdge, Filter::Linear},
                                           WrapCase{Wrap::ClampToBorder, Filter::Linear}),
                         [](const auto& info) {
                             std::string name = std::string(wrapName(info.param.wrap)) + "_" +
                                                std::string(filterName(info.param.filter));
                             return name;
                         });

// Per-axis wrap: REPEAT along u, CLAMP_TO_EDGE along v.
TEST_F(GpuTest, WrapModesArePerAxis) {
    const Image image = distinctTexels();
    const Texture texture = Texture::create2D(context(), image, {.mipmaps = false});
    SamplerDesc sampler = SamplerDesc::nearest(Wrap::Repeat);
    sampler.wrapV = Wrap::ClampToEdge;
    const QuadRender quad{.uvMin = {-2.0f, -2.0f}, .uvMax = {3.0f, 3.0f}, .size = 160};
    const Image actual = renderTexturedQuad(engine(), texture, sampler, quad);
    expectWithinBounds("wrap-per-axis", actual, referenceQuad(image, sampler, quad), 0.0);
    // Bottom row (v = 2.98, clamped to the last texel row 3) and top row (v < 0: row 0) differ in green.
    EXPECT_NEAR(actual.at(80, 0, 1), image.at(0, 0, 1), 0.5f / 255);
    EXPECT_NEAR(actual.at(80, 159, 1), image.at(0, 3, 1), 0.5f / 255);
}

} // namespace
} // namespace texgraph::testing
