// Minification through a mip chain (NEAREST and LINEAR mip modes, bilinear within levels) against the
// range the double-precision reference allows for the device's filtering precision.
#include "filter_bounds.hpp"
#include "gpu_test.hpp"
#include "quad_render.hpp"
#include "texgraph/mipmap.hpp"
#include "texgraph/procedural.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

struct MinifyCase {
    MipMode mipMode;
    float uvSpan; // texture repeats over the quad: the footprint, so the level of detail
};

class Minification : public GpuTest, public ::testing::WithParamInterface<MinifyCase> {};

TEST_P(Minification, StaysWithinTheFilteringPrecisionOfTheReference) {
    const auto [mipMode, uvSpan] = GetParam();
    // Value noise: every level differs from its neighbours, so a wrong level or weight shows.
    Image image = makeNoise(64, 4, 7);
    image.colorSpace = ColorSpace::Linear; // filtered as stored: the comparison needs no sRGB decoding
    const auto levels = generateMipChain(image);
    const Texture texture = Texture::create2DFromLevels(context(), levels, {.name = "noise"});
    const SamplerDesc sampler{.magFilter = Filter::Linear,
                              .minFilter = Filter::Linear,
                              .mipMode = mipMode,
                              .wrapU = Wrap::Repeat,
                              .wrapV = Wrap::Repeat,
                              .wrapW = Wrap::Repeat};
    const QuadRender quad{.uvMin = {0.0f, 0.0f}, .uvMax = {uvSpan, uvSpan}, .size = 48};
    const Image actual = renderTexturedQuad(engine(), texture, sampler, quad);

    Image exact(48, 48, 4, ColorSpace::Linear, Precision::F32);
    const double perPixel = static_cast<double>(uvSpan) / 48.0;
    const double lod = referenceLod(perPixel, 0.0, 0.0, perPixel, 64, 64);
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
            const auto uv = quadPixelUv(quad, x, y);
            const auto value = sampleReferenceMip(levels, sampler, uv.x, uv.y, lod);
            for (int c = 0; c < 4; ++c)
                exact.at(x, y, c) = static_cast<float>(value[static_cast<std::size_t>(c)]);
        }
    // The footprint here is axis-aligned and square, where every approximation of rho the specification
    // allows is exact: the level of detail gets no tolerance beyond float rounding.
    const auto range = referenceQuadRange(levels, sampler, quad, filterPrecisionOf(context()), 1e-4);
    expectWithinRange("minify-" + std::string(mipModeName(mipMode)) + "-" + std::to_string(uvSpan), actual,
                      range, exact, kLinearRgba8FilterThreshold);
}

INSTANTIATE_TEST_SUITE_P(MipModes, Minification,
                         ::testing::Values(MinifyCase{MipMode::Linear, 2.6f},
                                           MinifyCase{MipMode::Linear, 5.3f},
                                           MinifyCase{MipMode::Nearest, 2.6f},
                                           MinifyCase{MipMode::Nearest, 5.3f}),
                         [](const auto& info) {
                             return std::string(mipModeName(info.param.mipMode)) + "_" +
                                    std::to_string(static_cast<int>(info.param.uvSpan * 10));
                         });

} // namespace
} // namespace texgraph::testing
