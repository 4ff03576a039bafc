#include "technique_check.hpp"

#include <algorithm>
#include <iostream>

#include <gtest/gtest.h>

#include "golden.hpp"
#include "texgraph/auto_form.hpp"

namespace texgraph::testing {
namespace {

void expectWithin(const std::string& name, const Image& actual, const Image& expected, double bound, double fraction,
                  double hardFail) {
    if (fraction <= 0.0) {
        expectWithinBounds(name, actual, expected, bound);
        return;
    }
    const Tolerance tolerance{.maxDiff = bound, .fraction = fraction, .hardFail = hardFail < 0 ? bound : hardFail};
    const auto stats = compareImages(actual, expected, tolerance);
    const auto verdict = judge(stats, tolerance);
    std::cout << name << " [" << bound << "/255, " << fraction * 100 << "% allowed]: " << stats.describe() << "\n";
    EXPECT_TRUE(verdict.pass) << name << ": " << verdict.reason;
}

} // namespace

void expectFormsMatchReference(const Context& context, ShaderCompiler& shaders, const std::string& name,
                               const Technique& technique, const QuadView& quad, const FormBounds& bounds) {
    const Image reference = referenceTechniqueQuad(technique, quad);
    const Image fused =
        renderTechniqueQuad(context, shaders, technique, Form::MultiTexture, IntermediatePrecision::Rgba16F, quad);
    expectWithin(name + "-multitexture", fused, reference, bounds.fused, bounds.fraction, bounds.hardFail);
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
        const Image passes = renderTechniqueQuad(context, shaders, technique, Form::MultiPass, precision, quad);
        if (precision == IntermediatePrecision::Rgba8) {
            const Image quantized = referenceTechniqueQuad(technique, quad, {.quantizeBits = 8});
            expectWithin(label, passes, quantized, bound, bounds.fraction, bounds.hardFail);
            // Form equivalence: the stored stages may move the result by what the reference predicts.
            const double predicted = multiPassErrorBound255(technique, precision) + 0.5;
            expectWithin(label + "-vs-multitexture", passes, fused, predicted, bounds.fraction, bounds.hardFail);
        } else {
            expectWithin(label, passes, reference, bound, bounds.fraction, bounds.hardFail);
            expectWithin(label + "-vs-multitexture", passes, fused, 1.0, bounds.fraction, bounds.hardFail);
        }
    }
}

TextureSource checkerSource(int size, int cells, glm::vec4 a, glm::vec4 b, BaseFormat format) {
    TextureSource source;
    source.kind = TextureSource::Kind::Procedural;
    source.procedural = {.kind = ProceduralKind::Checker, .size = size, .cells = cells, .colorA = a, .colorB = b};
    source.colorSpace = ColorSpace::Linear;
    source.baseFormat = format;
    source.mipmaps = false;
    return source;
}

} // namespace texgraph::testing
