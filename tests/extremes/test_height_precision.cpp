// A height ramp stored in 8 bits against the same ramp in float: B = 0.5 x 0.3 u on the plane, whose exact
// bumped normal is one constant tilt (atan(0.15 / |Ou|) = 4.3 degrees, |Ou| = 2). Stored as floats, every
// variant reproduces it; stored in 8 bits the heights step by 1/255 where the ramp rises 0.3/256 a texel,
// so differences of neighbouring texels are 0 or 1/255 and the slopes terrace: a difference of one step over
// one texel is 1.0 in dh/du, 3.3 times the ramp's 0.3. No variant may give a NaN, and the 8-bit error must
// stay within that one-step bound.
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "mesh_render.hpp"
#include "technique_check.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/reference_bump.hpp"
#include "texgraph/technique_names.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

constexpr int kTexels = 256;
constexpr double kRise = 0.3, kScale = 0.5;

// The ramp h(u) = 0.3 u at texel centres, written as an 8-bit PNG or a float EXR.
std::filesystem::path rampFile(Precision precision) {
    Image ramp(kTexels, kTexels, 4, ColorSpace::Linear, precision);
    for (int y = 0; y < kTexels; ++y)
        for (int x = 0; x < kTexels; ++x) {
            const float h = static_cast<float>(kRise * (x + 0.5) / kTexels);
            for (int c = 0; c < 3; ++c)
                ramp.at(x, y, c) = precision == Precision::U8 ? std::round(h * 255.0f) / 255.0f : h;
            ramp.at(x, y, 3) = 1.0f;
        }
    const auto dir = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / "extremes";
    std::filesystem::create_directories(dir);
    const auto file = dir / (precision == Precision::U8 ? "ramp-8bit.png" : "ramp-float.exr");
    writeImage(file.string(), ramp);
    return file;
}

Technique rampNormals(BumpVariant variant, const std::filesystem::path& height) {
    Technique technique{
        .name = "ramp", .stages = {primaryColorStage()}, .primary = PrimaryColor::SurfaceNormal};
    technique.bump = {.variant = variant,
                      .height = {.kind = TextureSource::Kind::File,
                                 .path = height.string(),
                                 .colorSpace = ColorSpace::Linear,
                                 .mipmaps = false},
                      .sampler = SamplerDesc::bilinear(Wrap::ClampToEdge),
                      .scale = static_cast<float>(kScale),
                      .storage = BumpStorage::Rg32F};
    return technique;
}

TEST_F(GpuTest, EightBitHeightRampTerracesWithinOneStepAndFloatDoesNot) {
    const SurfaceShape plane{.kind = AnalyticSurface::Plane, .size = 1.0};
    const MeshData mesh = surfaceMesh(plane);
    // The middle 80 % of the square: at its edges a difference reads the clamped border (slope 0).
    Camera camera = Camera::orthographicOverSquare();
    camera.orthographicHalfHeight = 0.8f;
    const MeshView view{.camera = camera, .width = 128, .height = 128};
    const auto exact = [&](double u, double v) {
        return displacedNormal(
            plane, [](double s, double) { return kScale * kRise * s; }, u, v);
    };
    // Stored in 8 bits, a difference of neighbours is 0 or one step (1/255 over 1/256 of u), so the slopes
    // seen lie between 0 and 256/255 in dh/du: the tilt between flat and atan(0.5 x 256/255 / 2).
    const double trueTilt = glm::degrees(std::atan(kScale * kRise / 2.0));
    const double steepest = glm::degrees(std::atan(kScale * 256.0 / 255.0 / 2.0));
    const double stepBound = std::max(steepest - trueTilt, trueTilt) + 0.05;
    const auto eightBit = rampFile(Precision::U8), floating = rampFile(Precision::F32);
    for (const BumpVariant variant :
         {BumpVariant::Precomputed, BumpVariant::ForwardDifference, BumpVariant::CentralDifference}) {
        NormalError errors[2];
        for (const bool quantized : {false, true}) {
            const Technique technique = rampNormals(variant, quantized ? eightBit : floating);
            const Image image = renderTechniqueMesh(engine(), technique, Form::MultiTexture,
                                                    IntermediatePrecision::Rgba32F, mesh, view);
            saveForViewing(image, "extremes",
                           "ramp-" + std::string(bumpVariantName(variant)) +
                               (quantized ? "-8bit" : "-float"));
            EXPECT_EQ(countNonFinite(image), 0u);
            errors[quantized] = compareNormals(image, mesh, view, exact);
            EXPECT_EQ(errors[quantized].nonFinite, 0u);
            EXPECT_GT(errors[quantized].compared, 10000u);
        }
        std::cout << bumpVariantName(variant) << ": exact tilt " << trueTilt << " deg; float heights rms "
                  << errors[0].rmsDegrees << " max " << errors[0].maxDegrees << " deg; 8-bit rms "
                  << errors[1].rmsDegrees << " max " << errors[1].maxDegrees << " deg (one-step bound "
                  << stepBound << ")\n";
        EXPECT_LT(errors[0].maxDegrees, 0.05) << bumpVariantName(variant) << ": float heights are the ramp";
        EXPECT_GT(errors[1].rmsDegrees, 10.0 * errors[0].rmsDegrees) << "the terraces are visible";
        EXPECT_LE(errors[1].maxDegrees, stepBound) << bumpVariantName(variant);
    }
}

} // namespace
} // namespace texgraph::testing
