// Alpha-to-coverage into a 4x MSAA output, and coverage-preserving mip maps on the device.
//
// Alpha-to-coverage: an alpha gradient across the quad, resolved. Each pixel is the colour times k/4, k the
// samples covered: k takes only the values 0..4, never decreases with alpha, is 0 at alpha 0 and 4 at alpha
// 1, and stays within one sample of 4 * alpha, as Vulkan allows any such monotone mapping. lavapipe's was
// measured to be k = ceil(4 * alpha) (sample s is covered when alpha > s/4), the same in every pixel of a
// column: no dithering. Both forms, since the fused pass and the multi-pass form's present pass both write
// the output.
//
// Mips: the FOLIAGE tree at 64, 32, 16 and 8 pixels (levels 1 to 4 of its 128-texel chain), alpha-tested.
// With plain mips the distant trees lose their leaves; with coverage-preserving mips each keeps level 0's
// coverage, and the pixels that pass are exactly what the CPU chain predicts.
#include "gpu_test.hpp"
#include "technique_check.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/procedural.hpp"

#include <cmath>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

constexpr std::uint32_t kSize = 128;
constexpr glm::vec3 kColour{1.0f, 0.5f, 0.25f};

std::filesystem::path outputFile(const std::string& name) {
    const auto file = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / "alpha-coverage" / name;
    std::filesystem::create_directories(file.parent_path());
    return file;
}

// The pixel's alpha: vertex alpha from -0.25 (left edge) to 1.25 (right edge), clamped by the combiner, so
// both ends hold exact 0 and 1.
double gradientAlpha(int x) {
    return std::clamp(-0.25 + 1.5 * (x + 0.5) / kSize, 0.0, 1.0);
}

// A white texture modulating the vertex colour: the fragment is (kColour, gradient alpha).
Technique gradient(bool alphaToCoverage) {
    Stage stage;
    stage.texture = checkerSource(2, 1, glm::vec4(1.0f), glm::vec4(1.0f));
    stage.sampler = SamplerDesc::nearest();
    stage.mode = EnvMode::Modulate;
    Technique technique{.name = "alpha-to-coverage", .stages = {stage}, .primary = PrimaryColor::VertexColor};
    technique.alphaTest.alphaToCoverage = alphaToCoverage;
    return technique;
}

Image renderGradient(Engine& engine, const Technique& technique, Form form,
                     IntermediatePrecision intermediate) {
    const Context& context = engine.context();
    MeshData mesh = makePlane(1.0f, glm::vec2(0.0f), glm::vec2(1.0f));
    for (auto& vertex : mesh.vertices)
        vertex.color = glm::vec4(kColour, vertex.position.x < 0.0f ? -0.25f : 1.25f);
    const GpuMesh quad(context, mesh);
    TechniqueRenderer renderer = engine.techniqueRenderer();
    const RenderTarget target(context,
                              {.width = kSize, .height = 16, .format = TargetFormat::Rgba32F, .samples = 4});
    const Plan plan =
        compile(technique, {.form = form, .intermediate = intermediate}, context.capabilities());
    // The orthographic camera shows 2 units of height, so 16 of width here: the quad, stretched to 16 units,
    // fills the target.
    const TechniqueDraw draw{.mesh = &quad, .model = glm::scale(glm::mat4(1.0f), {8.0f, 1.0f, 1.0f})};
    renderer.render(plan, technique, std::span(&draw, 1),
                    {.camera = Camera::orthographicOverSquare(), .clearColor = {0, 0, 0, 0}}, target);
    return readback(context, target);
}

// The samples covered in each column, read from the resolved colour; -1 where the pixel is not colour * k/4
// or differs between the rows of the column.
std::vector<int> coveredSamples(const Image& image) {
    std::vector<int> samples;
    for (int x = 0; x < image.width; ++x) {
        const double k = image.at(x, 0, 0) / kColour.r * 4.0;
        int covered = static_cast<int>(std::lround(k));
        for (int y = 0; y < image.height; ++y)
            for (int c = 0; c < 3; ++c)
                if (std::abs(image.at(x, y, c) - kColour[c] * covered / 4.0f) > 1e-5f) covered = -1;
        samples.push_back(covered);
    }
    return samples;
}

// To look at: sRGB-encoded (float targets hold linear values) and opaque, since the target's alpha is not
// part of the picture.
Image asViewable(const Image& rendered) {
    Image image(rendered.width, rendered.height, 4, ColorSpace::Srgb, Precision::U8);
    const bool linear = rendered.colorSpace == ColorSpace::Linear;
    for (int y = 0; y < rendered.height; ++y)
        for (int x = 0; x < rendered.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                const float value = std::clamp(rendered.at(x, y, c), 0.0f, 1.0f);
                image.at(x, y, c) = linear ? linearToSrgb(value) : value;
            }
            image.at(x, y, 3) = 1.0f;
        }
    return image;
}

TEST_F(GpuTest, AlphaToCoverageQuantizesAlphaToFourSamples) {
    const bool lavapipe = context().capabilities().driverName == "llvmpipe";
    struct Case {
        Form form;
        IntermediatePrecision intermediate;
    };
    for (const auto& [form, intermediate] : {Case{Form::MultiTexture, IntermediatePrecision::Rgba16F},
                                             Case{Form::MultiPass, IntermediatePrecision::Rgba32F},
                                             Case{Form::MultiPass, IntermediatePrecision::Rgba16F}}) {
        const std::string label =
            std::string(formName(form)) + "-" + std::string(intermediateName(intermediate));
        const Image image = renderGradient(engine(), gradient(true), form, intermediate);
        writeImage(outputFile("gradient-" + label + ".png"), asViewable(image));
        const auto samples = coveredSamples(image);
        std::string levels;
        int seen[5] = {};
        for (int x = 0; x < static_cast<int>(kSize); ++x) {
            const int k = samples[static_cast<std::size_t>(x)];
            const double alpha = gradientAlpha(x);
            ASSERT_GE(k, 0) << label << ": column " << x << " is not colour * k/4 in every row";
            ASSERT_LE(k, 4) << label;
            ++seen[k];
            if (x > 0)
                EXPECT_GE(k, samples[static_cast<std::size_t>(x - 1)]) << label << ": monotone, column " << x;
            EXPECT_LE(std::abs(k - 4.0 * alpha), 1.0) << label << ": alpha " << alpha << " covered " << k;
            if (alpha == 0.0) EXPECT_EQ(k, 0) << label;
            if (alpha == 1.0) EXPECT_EQ(k, 4) << label;
            if (lavapipe)
                EXPECT_EQ(k, static_cast<int>(std::ceil(4.0 * alpha))) << label << ": alpha " << alpha;
        }
        for (int k = 0; k <= 4; ++k) {
            EXPECT_GT(seen[k], 0) << label << ": no pixel covered by " << k << " samples";
            levels += " " + std::to_string(k) + "/4: " + std::to_string(seen[k]) + " columns;";
        }
        std::cout << label << ": resolved levels" << levels << "\n";
    }
    // Without alpha-to-coverage every covered pixel takes all four samples: the quantization above is the
    // alpha's doing, not the target's.
    const auto all = coveredSamples(
        renderGradient(engine(), gradient(false), Form::MultiTexture, IntermediatePrecision::Rgba16F));
    for (int k : all)
        EXPECT_EQ(k, 4);
}

// Sharpened at the test's reference, the same gradient is a hard edge in the middle: fwidth of the ramp is
// its step per pixel, so (alpha - 0.5) / fwidth + 0.5 goes from 0 to 1 across one pixel, where alpha
// crosses 0.5. Every column further than a pixel and a half from there is covered by all samples or none,
// exactly as the alpha test keeps or discards it; plain alpha-to-coverage spreads the ramp over 0-4 of 4.
TEST_F(GpuTest, SharpenedCoverageIsTheAlphaTestAntialiased) {
    Technique technique = gradient(true);
    technique.alphaTest.function = CompareFunction::Greater;
    technique.alphaTest.reference = 0.5f;
    technique.alphaTest.sharpenCoverage = true;
    for (const Form form : {Form::MultiTexture, Form::MultiPass}) {
        const std::string label = "sharpened-" + std::string(formName(form));
        const Plan plan = compile(technique, {.form = form}, context().capabilities());
        EXPECT_NE(plan.text().find("coverage sharpened at the alpha test's reference"), std::string::npos)
            << plan.text();
        const Image image = renderGradient(engine(), technique, form, IntermediatePrecision::Rgba32F);
        writeImage(outputFile("gradient-" + label + ".png"), asViewable(image));
        const auto samples = coveredSamples(image);
        int partial = 0;
        for (int x = 0; x < static_cast<int>(kSize); ++x) {
            const int k = samples[static_cast<std::size_t>(x)];
            ASSERT_GE(k, 0) << label << ": column " << x << " is not colour * k/4 in every row";
            if (k != 0 && k != 4) ++partial;
            if (std::abs(x + 0.5 - kSize / 2.0) > 1.5)
                EXPECT_EQ(k, gradientAlpha(x) > 0.5 ? 4 : 0) << label << ": column " << x;
        }
        EXPECT_LE(partial, 2) << label;
    }
}

// ---- Coverage-preserving mips on the device
// ----------------------------------------------------------------

struct TreeTile {
    int x0, y0, size, level; // pixel rectangle (size x size at x0, y0) and the mip level it shows
};
constexpr TreeTile kTiles[] = {{0, 0, 64, 1}, {64, 0, 32, 2}, {96, 0, 16, 3}, {112, 0, 8, 4}};

TextureSource foliage(MipAlpha mips) {
    TextureSource texture;
    texture.procedural = {.kind = ProceduralKind::Foliage,
                          .size = 128,
                          .cells = 8,
                          .colorA = {0.25f, 0.55f, 0.2f, 1.0f},
                          .colorB = {0.4f, 0.26f, 0.13f, 1.0f},
                          .seed = 3};
    texture.mipOptions = {.alpha = mips, .coverageCutoff = 0.5f};
    return texture;
}

// The fraction of each tile's pixels the alpha-tested tree covers (not the magenta clear colour).
std::vector<double> renderedCoverage(Engine& engine, MipAlpha mips, const std::string& name) {
    const Context& context = engine.context();
    Stage stage{.texture = foliage(mips), .sampler = SamplerDesc::trilinear(Wrap::ClampToEdge)};
    stage.mode = EnvMode::Replace;
    Technique technique{.name = "distant-trees", .stages = {stage}};
    technique.alphaTest = {.function = CompareFunction::Greater, .reference = 0.5f};
    const GpuMesh quad(context, makePlane(1.0f, glm::vec2(0.0f), glm::vec2(1.0f)));
    std::vector<TechniqueDraw> draws;
    for (const auto& tile : kTiles) {
        // Orthographic over [-1, 1]^2: 64 pixels a unit; rows grow downwards.
        const glm::vec2 centre{(tile.x0 + tile.size / 2.0f) / 64.0f - 1.0f,
                               1.0f - (tile.y0 + tile.size / 2.0f) / 64.0f};
        const float half = tile.size / 128.0f;
        draws.push_back({.mesh = &quad,
                         .model = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(centre, 0.0f)),
                                             glm::vec3(half, half, 1.0f))});
    }
    TechniqueRenderer renderer = engine.techniqueRenderer();
    const RenderTarget target(context, {.width = kSize, .height = kSize, .format = TargetFormat::Rgba8Srgb});
    const Plan plan = compile(technique, {}, context.capabilities());
    renderer.render(plan, technique, draws,
                    {.camera = Camera::orthographicOverSquare(), .clearColor = {1.0f, 0.0f, 1.0f, 1.0f}},
                    target);
    const Image image = readback(context, target);
    writeImage(outputFile(name + ".png"), asViewable(image));
    std::vector<double> coverage;
    for (const auto& tile : kTiles) {
        int covered = 0;
        for (int y = tile.y0; y < tile.y0 + tile.size; ++y)
            for (int x = tile.x0; x < tile.x0 + tile.size; ++x)
                covered +=
                    !(image.at(x, y, 0) == 1.0f && image.at(x, y, 1) == 0.0f && image.at(x, y, 2) == 1.0f);
        coverage.push_back(static_cast<double>(covered) / (tile.size * tile.size));
    }
    return coverage;
}

TEST_F(GpuTest, CoveragePreservingMipsKeepDistantFoliageFromDissolving) {
    const Image base = loadTextureSourceImage(foliage(MipAlpha::Plain), {});
    const double level0 = alphaCoverage(base, 0.5f);
    for (const MipAlpha mips : {MipAlpha::Plain, MipAlpha::PreserveCoverage}) {
        const std::string name(mipAlphaName(mips));
        const auto predicted = alphaCoveragePerLevel(generateMipChain(base, foliage(mips).mipOptions), 0.5f);
        const auto rendered = renderedCoverage(engine(), mips, "trees-" + name);
        for (std::size_t i = 0; i < std::size(kTiles); ++i) {
            const auto& tile = kTiles[i];
            const double expected = predicted[static_cast<std::size_t>(tile.level)];
            std::cout << name << ": " << tile.size << " px (level " << tile.level << "): rendered "
                      << 100.0 * rendered[i] << "%, level " << 100.0 * expected << "%, level 0 "
                      << 100.0 * level0 << "%\n";
            // Pixel centres sample the level at its texel centres, so the device keeps exactly its texels.
            EXPECT_NEAR(rendered[i], expected, 1.0 / (tile.size * tile.size) + 1e-9)
                << name << " " << tile.size;
            if (mips == MipAlpha::PreserveCoverage)
                EXPECT_NEAR(rendered[i], level0, std::max(0.02, 1.0 / (tile.size * tile.size)))
                    << "the distant tree keeps its leaves at " << tile.size << " px";
            else if (tile.level >= 3)
                EXPECT_LT(rendered[i], 0.85 * level0)
                    << "plain mips thin the tree out at " << tile.size << " px";
        }
    }
}

} // namespace
} // namespace texgraph::testing
