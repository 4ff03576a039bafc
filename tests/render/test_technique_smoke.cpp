// Temporary: a two-stage technique in both forms against the reference.
#include "golden.hpp"
#include "gpu_test.hpp"
#include "quad_render.hpp"
#include "texgraph/plan.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

Technique twoStages() {
    Technique t;
    t.name = "checker-times-noise";
    t.material.diffuse = {0.9f, 0.8f, 0.7f, 1.0f};
    Stage checker;
    checker.texture.procedural = {.kind = ProceduralKind::Checker,
                                  .size = 16,
                                  .cells = 4,
                                  .colorA = {1, 0.5f, 0.25f, 1},
                                  .colorB = {0.2f, 0.4f, 0.9f, 0.5f}};
    checker.texture.colorSpace = ColorSpace::Linear;
    checker.sampler = SamplerDesc::nearest();
    checker.mode = EnvMode::Modulate;
    Stage noise = checker;
    noise.texture.procedural = {.kind = ProceduralKind::Noise, .size = 16, .cells = 2, .seed = 3};
    noise.mode = EnvMode::Add;
    t.stages = {checker, noise};
    return t;
}

TEST_F(GpuTest, TwoStageTechniqueBothForms) {
    const Technique technique = twoStages();
    const QuadRender quad{.size = 32};
    for (auto form : {Form::MultiTexture, Form::MultiPass})
        for (auto precision : {IntermediatePrecision::Rgba8, IntermediatePrecision::Rgba16F}) {
            const Plan plan =
                compile(technique, {.form = form, .intermediate = precision}, context().capabilities());
            std::cout << plan.text();
            const Image actual = renderTechniqueQuad(context(), shaders(), technique, form, precision, quad);
            ReferenceOptions options;
            if (form == Form::MultiPass && precision == IntermediatePrecision::Rgba8)
                options.quantizeBits = 8;
            const Image expected = referenceTechniqueQuad(technique, quad, options);
            expectWithinBounds(std::string("smoke-") + std::string(formName(form)) + "-" +
                                   std::string(intermediateName(precision)),
                               actual, expected, 1.0);
        }
}

} // namespace
} // namespace texgraph::testing
