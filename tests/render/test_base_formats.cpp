// Each OpenGL base format, uploaded and sampled on the GPU, yields the (Cs, As) of the fixed-function table:
//   ALPHA (0,0,0,A) · LUMINANCE (L,L,L,1) · LUMINANCE_ALPHA (L,L,L,A) · INTENSITY (I,I,I,I) · RGB (R,G,B,1) ·
//   RGBA.
// The expectations are written out here, not taken from the engine's table, so the two check each other.
#include "gpu_test.hpp"
#include "quad_render.hpp"

#include <array>
#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

// 2x2 RGBA texels with distinct channels: (R, G, B, A) = (0.2, 0.4, 0.6, 0.8) + 0.05 * texel index.
Image sourceImage(ColorSpace colorSpace) {
    Image image(2, 2, 4, colorSpace, Precision::U8);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x)
            for (int c = 0; c < 4; ++c)
                image.at(x, y, c) = 0.2f * static_cast<float>(c + 1) + 0.05f * static_cast<float>(x + 2 * y);
    quantizeToPrecision(image);
    return image;
}

std::array<float, 4> expectedSample(BaseFormat format, const Image& image, int x, int y) {
    const float r = image.at(x, y, 0), g = image.at(x, y, 1), b = image.at(x, y, 2), a = image.at(x, y, 3);
    switch (format) {
    case BaseFormat::Alpha:
        return {0, 0, 0, a};
    case BaseFormat::Luminance:
        return {r, r, r, 1};
    case BaseFormat::LuminanceAlpha:
        return {r, r, r, a};
    case BaseFormat::Intensity:
        return {r, r, r, r};
    case BaseFormat::Rgb:
        return {r, g, b, 1};
    case BaseFormat::Rgba:
        return {r, g, b, a};
    }
    return {};
}

class BaseFormats : public GpuTest, public ::testing::WithParamInterface<BaseFormat> {};

TEST_P(BaseFormats, ShaderSeesFixedFunctionValues) {
    const BaseFormat format = GetParam();
    const Image image = sourceImage(ColorSpace::Linear);
    const Texture texture = Texture::create2D(context(), image, {.baseFormat = format, .mipmaps = false});
    // A float target keeps the sampled values unquantized; pixel (x, y) is texel (x, y) with nearest
    // sampling.
    const Image actual = renderTexturedQuad(engine(), texture, SamplerDesc::nearest(Wrap::ClampToEdge),
                                            {.size = 2, .format = TargetFormat::Rgba32F});
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) {
            const auto expected = expectedSample(format, image, x, y);
            for (int c = 0; c < 4; ++c)
                EXPECT_NEAR(actual.at(x, y, c), expected[static_cast<std::size_t>(c)], 1e-6)
                    << baseFormatInfo(format).name << " texel (" << x << "," << y << ") channel " << c;
        }
}

INSTANTIATE_TEST_SUITE_P(AllSix, BaseFormats,
                         ::testing::Values(BaseFormat::Alpha, BaseFormat::Luminance,
                                           BaseFormat::LuminanceAlpha, BaseFormat::Intensity, BaseFormat::Rgb,
                                           BaseFormat::Rgba),
                         [](const auto& info) { return std::string(baseFormatInfo(info.param).name); });

// sRGB colour textures are decoded by the sampler, but alpha never is, also when a narrow format had to be
// widened (lavapipe has no R8G8_SRGB, so LUMINANCE_ALPHA moves its alpha to the A channel of RGBA8_SRGB).
TEST_F(GpuTest, SrgbLuminanceAlphaDecodesLuminanceButNotAlpha) {
    const Image image = sourceImage(ColorSpace::Srgb);
    const Texture texture =
        Texture::create2D(context(), image, {.baseFormat = BaseFormat::LuminanceAlpha, .mipmaps = false});
    const Image actual = renderTexturedQuad(engine(), texture, SamplerDesc::nearest(Wrap::ClampToEdge),
                                            {.size = 2, .format = TargetFormat::Rgba32F});
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) {
            const float luminance = srgbToLinear(image.at(x, y, 0));
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(actual.at(x, y, c), luminance, 2e-3);
            EXPECT_NEAR(actual.at(x, y, 3), image.at(x, y, 3), 1e-6);
        }
}

} // namespace
} // namespace texgraph::testing
