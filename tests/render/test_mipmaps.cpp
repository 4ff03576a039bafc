// Mip chains on the GPU: a 2x2 texture minified to one pixel reads level 1, which must be the 2x2 average,
// computed in linear light for sRGB textures (black and white average to 50 % linear, 188/255 encoded).
#include "gpu_test.hpp"
#include "quad_render.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

Image blackAndWhite(ColorSpace colorSpace) {
    Image image(2, 2, 4, colorSpace, Precision::U8);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) {
            const float v = (x + y) % 2 == 0 ? 0.0f : 1.0f;
            image.at(x, y, 0) = image.at(x, y, 1) = image.at(x, y, 2) = v;
            image.at(x, y, 3) = 1.0f;
        }
    return image;
}

// The quad covers the 1x1 target exactly, so the 2x2 texture is minified by 2: LOD 1.
Image sampleLevelOne(const Context& context, ShaderCompiler& shaders, const Image& image) {
    const Texture texture = Texture::create2D(context, image, {});
    EXPECT_EQ(texture.mipLevels(), 2u);
    SamplerDesc sampler = SamplerDesc::nearest(Wrap::Repeat);
    sampler.mipMode = MipMode::Nearest;
    return renderTexturedQuad(context, shaders, texture, sampler,
                              {.size = 1, .format = TargetFormat::Rgba32F});
}

TEST_F(GpuTest, LinearMipIsTheAverage) {
    const Image level1 = sampleLevelOne(context(), shaders(), blackAndWhite(ColorSpace::Linear));
    // round(0.5 * 255) / 255: the level is stored in 8 bits.
    EXPECT_NEAR(level1.at(0, 0, 0), 128.0f / 255.0f, 1e-6);
}

TEST_F(GpuTest, SrgbMipIsAveragedInLinearLight) {
    const Image level1 = sampleLevelOne(context(), shaders(), blackAndWhite(ColorSpace::Srgb));
    // Level 1 holds 188/255 encoded; the sampler decodes it: srgbToLinear(188/255) = 0.5029.
    EXPECT_NEAR(level1.at(0, 0, 0), srgbToLinear(188.0f / 255.0f), 2e-3);
    EXPECT_GT(level1.at(0, 0, 0), 0.45f); // a naive average of encoded values would decode to 0.216
}

TEST_F(GpuTest, TextureWithoutMipsOnRequest) {
    const Texture texture =
        Texture::create2D(context(), blackAndWhite(ColorSpace::Linear), {.mipmaps = false});
    EXPECT_EQ(texture.mipLevels(), 1u);
    const Texture full =
        Texture::create2D(context(), Image(640, 480, 4, ColorSpace::Srgb, Precision::U8), {});
    EXPECT_EQ(full.mipLevels(), 10u);
}

} // namespace
} // namespace texgraph::testing
