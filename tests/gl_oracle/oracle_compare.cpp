#include "oracle_compare.hpp"

#include "image_compare.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/plan.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <iostream>
#include <span>

namespace texgraph::testing {
namespace {

constexpr const char* kOutputFolder = "gl-oracle";

// The technique as the engine draws it, into an RGBA8 UNORM target with depth: GL's framebuffer format.
Image renderEngine(Engine& engine, const Technique& technique, Form form, IntermediatePrecision intermediate,
                   const OracleScene& scene) {
    const Context& context = engine.context();
    const Plan plan =
        compile(technique, {.form = form, .intermediate = intermediate}, context.capabilities());
    const GpuMesh mesh(context, scene.mesh);
    TechniqueRenderer renderer = engine.techniqueRenderer();
    const RenderTarget target(
        context,
        {.width = scene.width, .height = scene.height, .format = TargetFormat::Rgba8Unorm, .depth = true});
    const TechniqueDraw draw{.mesh = &mesh, .model = scene.model};
    const glm::vec4& clear = scene.clearColor;
    renderer.render(plan, technique, std::span(&draw, 1),
                    {.camera = scene.camera, .clearColor = {clear.r, clear.g, clear.b, clear.a}}, target);
    return readback(context, target);
}

// Every pixel on the quad; on a mesh in perspective, the pixels whose 3x3 neighbourhood is all covered or all
// background in GL's coverage: two rasterizers may differ on the outline's pixels, which says nothing about
// texturing.
std::vector<std::uint8_t> comparedPixels(const GlRender& gl, const OracleScene& scene) {
    const int width = static_cast<int>(scene.width), height = static_cast<int>(scene.height);
    std::vector<std::uint8_t> mask(gl.covered.size(), 1);
    if (!scene.silhouettes) return mask;
    auto covered = [&](int x, int y) {
        x = std::clamp(x, 0, width - 1);
        y = std::clamp(y, 0, height - 1);
        return gl.covered[static_cast<std::size_t>(y * width + x)];
    };
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    if (covered(x + dx, y + dy) != covered(x, y))
                        mask[static_cast<std::size_t>(y * width + x)] = 0;
    return mask;
}

// The largest spread of any channel over the compared pixels, in 1/255.
double spread255(const Image& image, const std::vector<std::uint8_t>& mask) {
    double widest = 0.0;
    for (int c = 0; c < 4; ++c) {
        float low = 1e30f, high = -1e30f;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                if (mask[static_cast<std::size_t>(y * image.width + x)]) {
                    low = std::min(low, image.at(x, y, c));
                    high = std::max(high, image.at(x, y, c));
                }
        widest = std::max(widest, static_cast<double>(high - low) * 255.0);
    }
    return widest;
}

// texgraph | GL | difference (scaled to show), side by side.
Image sideBySide(const Image& engine, const Image& gl) {
    const Image difference = differenceImage(engine, gl);
    const int width = engine.width, gap = 2;
    Image sheet(3 * width + 2 * gap, engine.height, 4, ColorSpace::Linear, Precision::U8);
    std::fill(sheet.pixels.begin(), sheet.pixels.end(), 1.0f);
    for (int y = 0; y < engine.height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 4; ++c) {
                sheet.at(x, y, c) = engine.at(x, y, c);
                sheet.at(width + gap + x, y, c) = gl.at(x, y, c);
                sheet.at(2 * (width + gap) + x, y, c) =
                    c < difference.channels ? difference.at(x, y, c) : 1.0f;
            }
    return sheet;
}

void expectWithin(const std::string& label, const Image& engine, const GlRender& gl,
                  const std::vector<std::uint8_t>& mask, double bound, const OracleBounds& bounds) {
    const Tolerance tolerance{.maxDiff = bound,
                              .fraction = bounds.fraction,
                              .hardFail = bounds.hardFail < 0 ? bound : bounds.hardFail};
    const ImageStats stats = compareImagesMasked(engine, gl.image, mask, tolerance);
    const Verdict verdict = judge(stats, tolerance);
    std::cout << label << " vs GL [" << bound << "/255, " << bounds.fraction * 100
              << "% allowed]: " << stats.describe() << "\n";
    if (!verdict.pass) saveForViewing(sideBySide(engine, gl.image), kOutputFolder, label + "-engine-gl-diff");
    EXPECT_TRUE(verdict.pass) << label << " differs from OpenGL: " << verdict.reason << " ("
                              << stats.describe() << "); see " << kOutputFolder << "/" << label
                              << "-engine-gl-diff.png";
}

} // namespace

OracleScene quadScene(const QuadView& quad) {
    return {.mesh = makePlane(1.0f, quad.uvMin, quad.uvMax),
            .camera = Camera::orthographicOverSquare(),
            .width = quad.size,
            .height = quad.size};
}

OracleScene sphereScene(std::uint32_t size) {
    return {.mesh = makeUvSphere(1.0f, 48, 24),
            .camera = Camera{.eye = {0.6f, -3.0f, 1.4f}, .target = {0.0f, 0.0f, 0.0f}},
            .width = size,
            .height = size,
            .silhouettes = true};
}

OracleScene torusScene(std::uint32_t size) {
    return {.mesh = makeTorus(1.0f, 0.4f, 48, 24),
            .camera = Camera{.eye = {0.4f, -2.8f, 2.2f}, .target = {0.0f, 0.0f, 0.0f}},
            .width = size,
            .height = size,
            .silhouettes = true};
}

void expectEngineMatchesGl(Engine& engine, const std::string& name, const Technique& technique,
                           const OracleScene& scene, const OracleBounds& bounds, bool varies) {
    const GlRender gl = renderWithGl(technique, GlScene{.mesh = &scene.mesh,
                                                        .model = scene.model,
                                                        .camera = scene.camera,
                                                        .width = scene.width,
                                                        .height = scene.height,
                                                        .light = {},
                                                        .clearColor = scene.clearColor,
                                                        .baseDir = {}});
    saveForViewing(gl.image, kOutputFolder, name + "-gl");
    const std::vector<std::uint8_t> mask = comparedPixels(gl, scene);
    const auto compared = static_cast<std::size_t>(std::count(mask.begin(), mask.end(), 1));
    ASSERT_GE(compared, mask.size() / 4) << name << ": too few pixels to compare away from the outline";
    if (varies)
        EXPECT_GE(spread255(gl.image, mask), 8.0)
            << name << ": the GL image is one flat colour where the configuration should vary";
    struct FormCase {
        Form form;
        IntermediatePrecision precision;
        double bound;
        const char* label;
    };
    for (const FormCase& form :
         {FormCase{Form::MultiTexture, IntermediatePrecision::Rgba16F, bounds.multitexture, "multitexture"},
          FormCase{Form::MultiPass, IntermediatePrecision::Rgba32F, bounds.multipass32, "multipass-rgba32f"},
          FormCase{Form::MultiPass, IntermediatePrecision::Rgba16F, bounds.multipass16, "multipass-rgba16f"},
          FormCase{Form::MultiPass, IntermediatePrecision::Rgba8, bounds.multipass8, "multipass-rgba8"}}) {
        const Image rendered = renderEngine(engine, technique, form.form, form.precision, scene);
        expectWithin(name + "-" + form.label, rendered, gl, mask, form.bound, bounds);
    }
}

} // namespace texgraph::testing
