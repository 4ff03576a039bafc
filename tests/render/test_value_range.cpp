// UNBOUNDED stage values and the tone curves they feed. A technique whose stages leave [0, 1] keeps its
// colour above 1 in every float form, as the double-precision reference computes it, and is clamped as
// fixed function clamps it with UNIT values; an RGBA8 intermediate, which would clamp it, is refused. Through
// texgraph-view, a sky of up to 16 times white behind the scene: the .exr keeps the drawn light linear
// (values above 1), the picture is each curve's double-precision twin of that light (within one 8-bit step,
// the scene's half-float target against the .exr's float one), and --tonemap none clamps as before.
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "plan_limits.hpp"
#include "quad_render.hpp"
#include "quad_scene.hpp"
#include "run_program.hpp"
#include "technique_check.hpp"
#include "texgraph/error.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/tone_map.hpp"
#include "texview_run.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;

constexpr CombineSource kTexture{SourceKind::Texture}, kPrevious{SourceKind::Previous},
    kConstant{SourceKind::Constant};

// The material colour MODULATEd by a checker at RGB_SCALE 2, then a constant ADDed: up to 2 * 0.9 * 0.95 +
// 0.6 = 2.31 in red, which UNIT values clamp at each stage.
Technique brightTechnique(ValueRange range) {
    Technique technique;
    technique.name = "bright";
    technique.valueRange = range;
    technique.material.diffuse = {0.9f, 0.6f, 0.3f, 0.8f};
    Stage doubled;
    doubled.texture = checkerSource(8, 2, {0.95f, 0.7f, 0.2f, 1.0f}, {0.4f, 0.9f, 0.6f, 1.0f});
    doubled.sampler = SamplerDesc::nearest();
    doubled.mode = EnvMode::Combine;
    doubled.combine.rgb = {
        .function = CombineFunction::Modulate, .sources = {kTexture, kPrevious}, .scale = 2};
    doubled.combine.alpha = {.function = CombineFunction::Modulate, .sources = {kTexture, kPrevious}};
    Stage added;
    added.mode = EnvMode::Combine;
    added.constant = {0.6f, 0.3f, 0.1f, 0.5f};
    added.combine.rgb = {.function = CombineFunction::Add, .sources = {kConstant, kPrevious}};
    added.combine.alpha = {.function = CombineFunction::Add, .sources = {kConstant, kPrevious}};
    technique.stages = {doubled, added};
    return technique;
}

float largest(const Image& image, int channel) {
    float most = -1e30f;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            most = std::max(most, image.at(x, y, channel));
    return most;
}

TEST_F(GpuTest, UnboundedStageValuesKeepLightAboveOneInEveryFloatForm) {
    const QuadView quad{.size = 16};
    const Image reference = referenceTechniqueQuad(brightTechnique(ValueRange::Unbounded), quad);
    // 0.95 is stored as the 8-bit 242 / 255.
    EXPECT_NEAR(largest(reference, 0), 2.0 * 0.9 * (242.0 / 255.0) + 0.6, 1e-6);
    EXPECT_LE(largest(reference, 3), 1.0f); // alpha is still a coverage: 0.8 + 0.5 clamps
    const Image clamped = referenceTechniqueQuad(brightTechnique(ValueRange::Unit), quad);
    EXPECT_EQ(largest(clamped, 0), 1.0f);
    struct Case {
        Form form;
        IntermediatePrecision intermediate;
        double bound255; // float arithmetic; RGBA16F keeps 11 bits of values up to 2.31
    };
    for (const Case& c : {Case{Form::MultiTexture, IntermediatePrecision::Rgba32F, 0.05},
                          Case{Form::MultiPass, IntermediatePrecision::Rgba32F, 0.05},
                          Case{Form::MultiPass, IntermediatePrecision::Rgba16F, 0.6}}) {
        SCOPED_TRACE(std::string(formName(c.form)) + " " + std::string(intermediateName(c.intermediate)));
        const Image drawn = renderTechniqueQuad(engine(), brightTechnique(ValueRange::Unbounded), c.form,
                                                c.intermediate, quad);
        const Tolerance tolerance{.maxDiff = c.bound255, .fraction = 0.0, .hardFail = c.bound255};
        const ImageStats stats = compareImages(drawn, reference, tolerance);
        std::cout << "[unbounded] " << formName(c.form) << " " << intermediateName(c.intermediate) << ": "
                  << stats.describe() << " (largest red " << largest(drawn, 0) << ")\n";
        EXPECT_TRUE(judge(stats, tolerance).pass) << stats.describe();
    }
    // The same technique with UNIT values is fixed function's, clamped at each stage, in every form.
    expectFormsMatchReference(engine(), "value-range-unit", brightTechnique(ValueRange::Unit), quad);
}

TEST(ValueRange, AnRgba8IntermediateIsRefusedForUnboundedValues) {
    try {
        compile(brightTechnique(ValueRange::Unbounded),
                {.form = Form::MultiPass, .intermediate = IntermediatePrecision::Rgba8}, lavapipeLimits());
        FAIL() << "compiled";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("\"bright\""), std::string::npos) << message;
        EXPECT_NE(message.find("RGBA8"), std::string::npos) << message;
        EXPECT_NE(message.find("rgba16f"), std::string::npos) << message;
    }
    EXPECT_NO_THROW(compile(brightTechnique(ValueRange::Unbounded),
                            {.form = Form::MultiPass, .intermediate = IntermediatePrecision::Rgba16F},
                            lavapipeLimits()));
}

constexpr int kWidth = 64, kHeight = 48;

// A 2:1 equirectangular sky whose light rises from 1/16 at the horizon to 16 at the zenith, warm on one side
// and cool on the other, over a black ground.
fs::path writeBrightSky(const fs::path& dir) {
    return writeSky(dir / "bright.exr", 64, 32, [](int x, int y) {
        const float light = y < 16 ? std::exp2(4.0f - 8.0f * static_cast<float>(y) / 15.0f) : 0.0f;
        const float warm = static_cast<float>(x) / 63.0f;
        return glm::vec4(light * (0.4f + 0.6f * warm), light * 0.7f, light * (1.0f - 0.6f * warm), 1.0f);
    });
}

// A small grey quad low in the view, under a camera that looks up at the sky.
fs::path skyScene(const fs::path& dir) {
    QuadScene scene;
    scene.materials = {{{"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.8, 0.8, 1}}}}}};
    scene.quads = {{0, {0, -2.5f, 0}}};
    scene.extra = {
        {"cameras", {{{"type", "perspective"}, {"perspective", {{"yfov", 1.2}, {"znear", 0.1}}}}}}};
    // Pitched up by 0.5 radians about x: quaternion (sin 0.25, 0, 0, cos 0.25).
    scene.extraNodes = {{{"camera", 0},
                         {"translation", {0, 0, 6}},
                         {"rotation", {std::sin(0.25), 0.0, 0.0, std::cos(0.25)}}}};
    return writeQuadScene(dir, scene);
}

TEST(ToneCurves, ThePictureIsEachCurvesTwinOfTheLinearLight) {
    const fs::path dir = freshOutputDirectory("value-range-tone-curves");
    const fs::path scene = skyScene(dir), sky = writeBrightSky(dir);
    const std::vector<std::string> common{
        "--size",     std::to_string(kWidth) + "x" + std::to_string(kHeight),
        "--camera",   "0",
        "--env",      sky.string(),
        "--env-size", "32"};
    auto with = [&](std::vector<std::string> extra) {
        extra.insert(extra.begin(), common.begin(), common.end());
        return extra;
    };
    // The linear light is the same for every curve (the .exr never sees one).
    const Image linear = texviewImage(scene, dir / "linear.exr", with({"--tonemap", "neutral"}));
    ASSERT_FALSE(linear.empty());
    EXPECT_GT(largest(linear, 1), 1.5f) << "the sky's light above 1 is kept";
    const Image clamped = texviewImage(scene, dir / "clamped.exr", with({"--tonemap", "none"}));
    ASSERT_FALSE(clamped.empty());
    EXPECT_LE(largest(clamped, 1), 1.0f) << "--tonemap none clamps every stage value";
    for (const ToneMapperInfo& curve : toneMappers()) {
        SCOPED_TRACE(curve.name);
        const fs::path file = dir / (std::string(curve.name) + ".png");
        const Image picture = texviewImage(scene, file, with({"--tonemap", std::string(curve.name)}));
        ASSERT_FALSE(picture.empty());
        const Image& light = curve.mapper == ToneMapper::None ? clamped : linear;
        int worst = 0, beyondOne = 0, distinct = 0;
        std::vector<bool> seen(256, false);
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const glm::dvec3 mapped =
                    toneMap(curve.mapper, {light.at(x, y, 0), light.at(x, y, 1), light.at(x, y, 2)});
                for (int c = 0; c < 3; ++c) {
                    const int expected = linearToSrgbCode(static_cast<float>(mapped[c]));
                    const int actual = static_cast<int>(std::lround(picture.at(x, y, c) * 255.0f));
                    worst = std::max(worst, std::abs(actual - expected));
                    beyondOne += std::abs(actual - expected) > 1;
                    if (c == 1 && !seen[static_cast<std::size_t>(actual)]) ++distinct, seen[actual] = true;
                }
            }
        std::cout << "[tone curve " << curve.name << "] worst " << worst << "/255, " << beyondOne
                  << " values beyond 1/255 of " << 3 * kWidth * kHeight << ", " << distinct
                  << " distinct green levels\n";
        EXPECT_LE(worst, 2);
        EXPECT_LE(beyondOne,
                  3 * kWidth * kHeight / 200); // half a per cent: half-float steps near a code edge
        EXPECT_GT(distinct, 20) << "a picture of many levels, not a flat one";
    }
}

} // namespace
} // namespace texgraph::testing
