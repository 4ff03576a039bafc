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
Image sampleLevelOne(Engine& engine, const Image& image) {
    const Context& context = engine.context();
    const Texture texture = Texture::create2D(context, image, {});
    EXPECT_EQ(texture.mipLevels(), 2u);
    SamplerDesc sampler = SamplerDesc::nearest(Wrap::Repeat);
    sampler.mipMode = MipMode::Nearest;
    return renderTexturedQuad(engine, texture, sampler, {.size = 1, .format = TargetFormat::Rgba32F});
}

TEST_F(GpuTest, LinearMipIsTheAverage) {
    const Image level1 = sampleLevelOne(engine(), blackAndWhite(ColorSpace::Linear));
    // round(0.5 * 255) / 255: the level is stored in 8 bits.
    EXPECT_NEAR(level1.at(0, 0, 0), 128.0f / 255.0f, 1e-6);
}

TEST_F(GpuTest, SrgbMipIsAveragedInLinearLight) {
    const Image level1 = sampleLevelOne(engine(), blackAndWhite(ColorSpace::Srgb));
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

namespace texgraph::testing {
namespace {

// A magnified quad samples level 0, unless the sampler's LOD range or bias says otherwise.
float sampleMagnified(Engine& engine, const SamplerDesc& sampler) {
    const Context& context = engine.context();
    // Level 0 is black and white (linear average 0.5), level 1 is given as 0.25 grey to tell them apart.
    Image level0 = blackAndWhite(ColorSpace::Linear);
    Image level1(1, 1, 4, ColorSpace::Linear, Precision::U8);
    level1.pixels = {64.0f / 255, 64.0f / 255, 64.0f / 255, 1.0f};
    const std::vector<Image> levels{level0, level1};
    const Texture texture = Texture::create2DFromLevels(context, levels, {});
    // 8x8 pixels over the 2x2 texture: magnification (LOD -2). Pixel (1,1) lies inside texel (0,0), black.
    const Image image =
        renderTexturedQuad(engine, texture, sampler, {.size = 8, .format = TargetFormat::Rgba32F});
    return image.at(1, 1, 0);
}

TEST_F(GpuTest, MinLodForcesACoarserLevel) {
    SamplerDesc sampler = SamplerDesc::nearest(Wrap::Repeat);
    sampler.mipMode = MipMode::Nearest;
    EXPECT_NEAR(sampleMagnified(engine(), sampler), 0.0f, 1e-6);
    sampler.minLod = 1.0f;
    EXPECT_NEAR(sampleMagnified(engine(), sampler), 64.0f / 255, 1e-6);
}

TEST_F(GpuTest, LodBiasSelectsALevel) {
    SamplerDesc sampler = SamplerDesc::nearest(Wrap::Repeat);
    sampler.mipMode = MipMode::Nearest;
    sampler.minFilter = Filter::Nearest;
    sampler.lodBias = 3.0f; // LOD -2 + 3 = 1: minification, level 1
    EXPECT_NEAR(sampleMagnified(engine(), sampler), 64.0f / 255, 1e-6);
}

TEST_F(GpuTest, MipModeNoneReadsLevelZeroWhenMinified) {
    // Minified (LOD 1) but MipMode::None: the base level, averaged by nothing.
    Image level0 = blackAndWhite(ColorSpace::Linear);
    const Texture texture = Texture::create2D(context(), level0, {});
    const Image image = renderTexturedQuad(engine(), texture, SamplerDesc::nearest(Wrap::Repeat),
                                           {.size = 1, .format = TargetFormat::Rgba32F});
    const float v = image.at(0, 0, 0);
    EXPECT_TRUE(v == 0.0f || v == 1.0f) << "a level-0 texel, not the 0.5 average: " << v;
}

} // namespace
} // namespace texgraph::testing
