// Textures and samplers: oversize images, sampler caching and limits, cube maps, GPU timestamps.
#include "gpu_test.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/gpu_timer.hpp"
#include "texgraph/gpu/sampler_cache.hpp"
#include "texgraph/gpu/texture.hpp"
#include "texgraph/procedural.hpp"

#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

// One row longer than lavapipe's 16384 limit, and only 64 KiB.
Image oversizeRow(const Context& context) {
    const int width = static_cast<int>(context.capabilities().maxImageDimension2D) + 1;
    return Image(width, 1, 4, ColorSpace::Srgb, Precision::U8);
}

TEST_F(GpuTest, OversizeImageIsAClearError) {
    try {
        Texture::create2D(context(), oversizeRow(context()), {.name = "wide.png"});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("wide.png"), std::string::npos) << message;
        EXPECT_NE(message.find("larger than the device's maximum"), std::string::npos) << message;
    }
}

TEST_F(GpuTest, OversizeImageDownscalesWhenAsked) {
    const Texture texture = Texture::create2D(context(), oversizeRow(context()),
                                              {.mipmaps = false, .oversize = OversizePolicy::Downscale});
    EXPECT_LE(texture.width(), context().capabilities().maxImageDimension2D);
    EXPECT_EQ(texture.width(), (context().capabilities().maxImageDimension2D + 1) / 2);
}

TEST_F(GpuTest, SamplersAreCachedByDescription) {
    SamplerCache cache(context());
    const auto& a = cache.get(SamplerDesc::trilinear());
    const auto& b = cache.get(SamplerDesc::trilinear());
    EXPECT_EQ(&a, &b);
    EXPECT_EQ(cache.size(), 1u);
    SamplerDesc border = SamplerDesc::bilinear(Wrap::ClampToBorder);
    border.borderColor = {0.1f, 0.2f, 0.3f, 1.0f};
    SamplerDesc aniso = SamplerDesc::trilinear();
    aniso.maxAnisotropy = 16.0f;
    SamplerDesc biased = SamplerDesc::trilinear();
    biased.lodBias = 1.5f;
    biased.minLod = 1.0f;
    biased.maxLod = 3.0f;
    cache.get(border);
    cache.get(aniso);
    cache.get(biased);
    EXPECT_EQ(cache.size(), 4u);
    EXPECT_NE(&cache.get(border), &a);
}

TEST_F(GpuTest, SamplerLimitsAreErrors) {
    SamplerCache cache(context());
    SamplerDesc tooMuch = SamplerDesc::trilinear();
    tooMuch.maxAnisotropy = context().capabilities().maxSamplerAnisotropy * 2.0f;
    EXPECT_THROW(cache.get(tooMuch), Error);
    SamplerDesc inverted = SamplerDesc::trilinear();
    inverted.minLod = 4.0f;
    inverted.maxLod = 1.0f;
    EXPECT_THROW(cache.get(inverted), Error);
}

TEST_F(GpuTest, CubeMapFromSixFaces) {
    std::array<Image, 6> faces;
    for (int i = 0; i < 6; ++i)
        faces[static_cast<std::size_t>(i)] = makeChecker(32, 4, {1, 0, 0, 1}, {0, 0, 1, 1});
    const Texture cube = Texture::createCube(context(), faces, {});
    EXPECT_TRUE(cube.isCube());
    EXPECT_EQ(cube.mipLevels(), 6u);
    faces[2] = makeChecker(16, 4, {1, 0, 0, 1}, {0, 0, 1, 1});
    EXPECT_THROW(Texture::createCube(context(), faces, {}), Error);
}

TEST_F(GpuTest, TimestampsMeasureWholePasses) {
    // Clearing a 2048^2 RGBA32F image (64 MiB) is measurable work on any device; an empty scope is not.
    const auto image = GpuImage::create(context(), {.format = vk::Format::eR32G32B32A32Sfloat,
                                                    .extent = {2048, 2048},
                                                    .usage = vk::ImageUsageFlagBits::eTransferDst});
    GpuTimer timer(context(), 2);
    const WallClock clock;
    context().submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        timer.reset(cmd);
        const auto empty = timer.begin(cmd, "empty");
        timer.end(cmd, empty);
        const auto clear = timer.begin(cmd, "clear");
        transitionImage(cmd, *image.image, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eUndefined,
                        vk::ImageLayout::eTransferDstOptimal);
        cmd.clearColorImage(*image.image, vk::ImageLayout::eTransferDstOptimal,
                            vk::ClearColorValue{std::array<float, 4>{1, 2, 3, 4}},
                            vk::ImageSubresourceRange{.aspectMask = vk::ImageAspectFlagBits::eColor,
                                                      .levelCount = 1,
                                                      .layerCount = 1});
        timer.end(cmd, clear);
    });
    const double wall = clock.elapsedMs();
    const auto scopes = timer.results();
    ASSERT_EQ(scopes.size(), 2u);
    EXPECT_EQ(scopes[0].name, "empty");
    EXPECT_EQ(scopes[1].name, "clear");
    std::cout << "empty scope " << scopes[0].milliseconds << " ms, 64 MiB clear " << scopes[1].milliseconds
              << " ms, wall " << wall << " ms\n";
    EXPECT_GE(scopes[0].milliseconds, 0.0);
    EXPECT_GT(scopes[1].milliseconds, scopes[0].milliseconds);
    EXPECT_LE(scopes[1].milliseconds, wall + 1.0); // the GPU cannot have spent longer than the host waited
}

} // namespace
} // namespace texgraph::testing
