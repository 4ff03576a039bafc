#include "technique_check.hpp"

#include "golden.hpp"
#include "texgraph/gpu/auto_form.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/technique_names.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <gtest/gtest.h>
#include <iostream>
#include <optional>

namespace texgraph::testing {
namespace {

void expectWithin(const std::string& name, const Image& actual, const Image& expected, double bound,
                  double fraction, double hardFail) {
    if (fraction <= 0.0) {
        expectWithinBounds(name, actual, expected, bound);
        return;
    }
    const Tolerance tolerance{
        .maxDiff = bound, .fraction = fraction, .hardFail = hardFail < 0 ? bound : hardFail};
    const auto stats = compareImages(actual, expected, tolerance);
    const auto verdict = judge(stats, tolerance);
    std::cout << name << " [" << bound << "/255, " << fraction * 100 << "% allowed]: " << stats.describe()
              << "\n";
    EXPECT_TRUE(verdict.pass) << name << ": " << verdict.reason;
}

// What the form check renders and compares, on the quad or on a mesh.
struct Subject {
    std::function<Image(Form, IntermediatePrecision)> render;
    std::function<Image(std::optional<int> quantizeBits)> reference;
    // Expects `actual` within `bound` (1/255) of `expected`, with the fraction and hard-fail bound asked.
    std::function<void(const std::string& label, const Image& actual, const Image& expected, double bound)>
        expectWithin;
};

// Returns the MULTITEXTURE render.
Image expectFormsMatch(const std::string& name, const Technique& technique, const FormBounds& bounds,
                       const Subject& subject) {
    const Image reference = subject.reference(std::nullopt);
    const Image fused = subject.render(Form::MultiTexture, IntermediatePrecision::Rgba16F);
    subject.expectWithin(name + "-multitexture", fused, reference, bounds.fused);
    struct Case {
        IntermediatePrecision precision;
        double bound;
    };
    const double tieSteps = std::max(1.0, static_cast<double>(technique.stages.size()) - 1.0) + 0.01;
    const double multipass8 = bounds.multipass8 >= 0 ? bounds.multipass8 : tieSteps;
    for (const auto& [precision, bound] : {Case{IntermediatePrecision::Rgba32F, bounds.multipass32},
                                           Case{IntermediatePrecision::Rgba16F, bounds.multipass16},
                                           Case{IntermediatePrecision::Rgba8, multipass8}}) {
        const std::string label = name + "-multipass-" + std::string(intermediateName(precision));
        const Image passes = subject.render(Form::MultiPass, precision);
        if (precision == IntermediatePrecision::Rgba8) {
            subject.expectWithin(label, passes, subject.reference(8), bound);
            // Form equivalence: the stored stages may move the result by what the reference predicts.
            const double predicted = multiPassErrorBound255(technique, precision) + 0.5;
            subject.expectWithin(label + "-vs-multitexture", passes, fused, predicted);
        } else {
            subject.expectWithin(label, passes, reference, bound);
            subject.expectWithin(label + "-vs-multitexture", passes, fused, 1.0);
        }
    }
    return fused;
}

void expectWithinMasked(const std::string& name, const Image& actual, const Image& expected,
                        const std::vector<std::uint8_t>& mask, double bound, const FormBounds& bounds) {
    const Tolerance tolerance{.maxDiff = bound,
                              .fraction = bounds.fraction,
                              .hardFail = bounds.hardFail < 0 ? bound : bounds.hardFail};
    const auto stats = compareImagesMasked(actual, expected, mask, tolerance);
    const auto verdict = judge(stats, tolerance);
    std::string report = name + " [" + std::to_string(bound) + "/255, " +
                         std::to_string(bounds.fraction * 100) + "% allowed, hard fail " +
                         std::to_string(tolerance.hardFail) + "/255]: " + stats.describe();
    if (!verdict.pass)
        report += "\n  FAILED: " + verdict.reason +
                  writeFailureImages(TEXGRAPH_TEST_OUTPUT_DIR, name, actual, &expected);
    std::cout << report << std::endl;
    EXPECT_TRUE(verdict.pass) << report;
}

// The reliable covered pixels must be many and must not all be one colour.
void expectEnoughToCompare(const std::string& name, const MeshReference& reference,
                           std::size_t minimumCovered) {
    const std::size_t covered = reference.reliableCoveredCount();
    std::cout << name << ": " << reference.coveredCount() << " pixels covered, " << covered
              << " of them reliable; " << reference.unreliableCount() << " unreliable pixels skipped\n";
    EXPECT_GE(covered, minimumCovered) << name << ": too few reliable covered pixels to compare";
    glm::vec4 low(1e30f), high(-1e30f);
    for (int y = 0; y < reference.image.height; ++y)
        for (int x = 0; x < reference.image.width; ++x)
            if (reference.isCovered(x, y) && reference.isReliable(x, y))
                for (int c = 0; c < 4; ++c) {
                    low[c] = std::min(low[c], reference.image.at(x, y, c));
                    high[c] = std::max(high[c], reference.image.at(x, y, c));
                }
    const glm::vec4 spread = high - low;
    EXPECT_GE(std::max({spread.r, spread.g, spread.b}), 0.05f)
        << name << ": the reference is one flat colour";
}

// The mask's default edge tolerance is five times the vertex snapping of a device with 8 subpixel bits; a
// device with fewer bits snaps more coarsely and needs a wider one.
MeshView withDeviceTolerance(const Context& context, MeshView view) {
    const auto bits = static_cast<int>(context.physicalDevice().getProperties().limits.subPixelPrecisionBits);
    view.edgeTolerance = std::max(view.edgeTolerance, 5.0 * std::ldexp(1.0, -(bits + 1)));
    return view;
}

} // namespace

void expectFormsMatchReference(Engine& engine, const std::string& name, const Technique& technique,
                               const QuadView& quad, const FormBounds& bounds) {
    const Subject subject{
        .render =
            [&](Form form, IntermediatePrecision precision) {
                return renderTechniqueQuad(engine, technique, form, precision, quad);
            },
        .reference =
            [&](std::optional<int> quantizeBits) {
                return referenceTechniqueQuad(technique, quad, {.quantizeBits = quantizeBits});
            },
        .expectWithin =
            [&](const std::string& label, const Image& actual, const Image& expected, double bound) {
                expectWithin(label, actual, expected, bound, bounds.fraction, bounds.hardFail);
            }};
    expectFormsMatch(name, technique, bounds, subject);
}

void expectFormsMatchReference(Engine& engine, const std::string& name, const Technique& technique,
                               const MeshData& mesh, const MeshView& requestedView, const FormBounds& bounds,
                               std::size_t minimumCovered, const MeshImageLighting* lighting) {
    const Context& context = engine.context();
    const MeshView view = withDeviceTolerance(context, requestedView);
    ReferenceOptions options;
    if (lighting) options.imageLighting = lighting->reference;
    const MeshReference reference = referenceTechniqueMesh(technique, mesh, view, options);
    expectEnoughToCompare(name, reference, minimumCovered);
    const Subject subject{
        .render =
            [&](Form form, IntermediatePrecision precision) {
                return renderTechniqueMesh(engine, technique, form, precision, mesh, view, lighting);
            },
        .reference =
            [&](std::optional<int> quantizeBits) {
                if (!quantizeBits) return reference.image;
                ReferenceOptions quantized = options;
                quantized.quantizeBits = quantizeBits;
                return referenceTechniqueMesh(technique, mesh, view, quantized).image;
            },
        .expectWithin =
            [&](const std::string& label, const Image& actual, const Image& expected, double bound) {
                expectWithinMasked(label, actual, expected, reference.reliable, bound, bounds);
            }};
    const Image fused = expectFormsMatch(name, technique, bounds, subject);
    const auto sheet = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / "mesh-reference" / (name + ".png");
    std::filesystem::create_directories(sheet.parent_path());
    writeImage(sheet, referenceSheet(fused, reference));
}

Technique baseFormatTechnique(EnvMode mode, BaseFormat format) {
    Technique technique;
    technique.name = std::string(envModeName(mode)) + "-" + std::string(baseFormatInfo(format).name);
    technique.material.diffuse = {0.8f, 0.6f, 0.4f, 0.7f};
    Stage first;
    first.texture = checkerSource(8, 2, {0.9f, 0.9f, 0.5f, 0.8f}, {0.3f, 0.8f, 0.6f, 0.4f});
    first.sampler = SamplerDesc::nearest();
    first.mode = EnvMode::Modulate;
    Stage second;
    second.texture = checkerSource(8, 4, {1.0f, 0.5f, 0.25f, 0.9f}, {0.2f, 0.7f, 0.9f, 0.3f}, format);
    second.sampler = SamplerDesc::nearest();
    second.mode = mode;
    second.constant = {0.3f, 0.6f, 0.9f, 0.5f};
    technique.stages = {first, second};
    return technique;
}

TextureSource checkerSource(int size, int cells, glm::vec4 a, glm::vec4 b, BaseFormat format) {
    TextureSource source;
    source.kind = TextureSource::Kind::Procedural;
    source.procedural = {
        .kind = ProceduralKind::Checker, .size = size, .cells = cells, .colorA = a, .colorB = b};
    source.colorSpace = ColorSpace::Linear;
    source.baseFormat = format;
    source.mipmaps = false;
    return source;
}

Stage primaryColorStage() {
    Stage stage;
    stage.mode = EnvMode::Combine;
    stage.combine.rgb.function = CombineFunction::Replace;
    stage.combine.rgb.sources[0] = {SourceKind::PrimaryColor};
    stage.combine.alpha.function = CombineFunction::Replace;
    stage.combine.alpha.sources[0] = {SourceKind::PrimaryColor};
    return stage;
}

} // namespace texgraph::testing
