// Cube-map extra passes: the box rendered into six faces, then sampled by direction, in both forms at every
// intermediate precision (which the cube map is stored at), against the double-precision reference that
// shades the same box at every texel centre and samples it with seamless filtering.
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "technique_check.hpp"
#include "texgraph/technique_json.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

struct FormCase {
    Form form;
    IntermediatePrecision precision;
};

constexpr FormCase kForms[] = {{Form::MultiTexture, IntermediatePrecision::Rgba16F},
                               {Form::MultiTexture, IntermediatePrecision::Rgba32F},
                               {Form::MultiPass, IntermediatePrecision::Rgba32F},
                               {Form::MultiPass, IntermediatePrecision::Rgba16F},
                               {Form::MultiPass, IntermediatePrecision::Rgba8}};

std::string label(const std::string& name, const FormCase& c) {
    return name + "-" + std::string(formName(c.form)) + "-" + std::string(intermediateName(c.precision));
}

// The reference stores the cube's texels as the precision does (reference_fragment.cpp: RGBA16F rounds
// toward zero, as lavapipe does, which matches to the bit); a device rounding half floats to nearest may
// differ by half a step, 0.125/255 at most below 1. RGBA8 multi-pass: one 8-bit tie step.
double storageBound(const FormCase& c) {
    switch (c.precision) {
    case IntermediatePrecision::Rgba8:
        return 1.01;
    case IntermediatePrecision::Rgba16F:
        return 0.13;
    case IntermediatePrecision::Rgba32F:
        return 0.05;
    }
    return 0.05;
}

ReferenceOptions referenceOptions(const FormCase& c) {
    ReferenceOptions options;
    options.cubeStorage = c.precision;
    if (c.form == Form::MultiPass && c.precision == IntermediatePrecision::Rgba8) options.quantizeBits = 8;
    return options;
}

void expectClose(const std::string& name, const ImageStats& stats, const Tolerance& tolerance) {
    std::cout << name << " [" << tolerance.maxDiff << "/255, " << tolerance.fraction * 100
              << "% allowed, hard " << tolerance.hardFail << "/255]: " << stats.describe() << "\n";
    const Verdict verdict = judge(stats, tolerance);
    EXPECT_TRUE(verdict.pass) << name << ": " << verdict.reason;
}

Technique cubeExample() {
    return readTechniqueFile(std::filesystem::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR) /
                             "extra_pass_cube_map.json");
}

// The example on the quad: uv0 made into directions (4u - 2, 4v - 2, 1) that cross from the +Z face into its
// four neighbours, nearest-sampled, so every pixel reads one texel of the reference's cube. A direction
// within float rounding of a texel edge may read its neighbour: at most 1 % of pixels, each by at most the
// largest difference between two texels of the box (the checker's contrast).
TEST_F(GpuTest, CubeMapPassMatchesTheReferenceOnTheQuad) {
    const Technique technique = cubeExample();
    const QuadView quad{.size = 64};
    for (const auto& c : kForms) {
        const Image reference = referenceTechniqueQuad(technique, quad, referenceOptions(c));
        const Image render = renderTechniqueQuad(engine(), technique, c.form, c.precision, quad);
        const Tolerance tolerance{.maxDiff = storageBound(c),
                                  .fraction = 0.01,
                                  .hardFail = 0.9 * 0.9 * 255.0 - 0.3 * 0.2 * 255.0 + 1.0};
        expectClose(label("cube-quad", c), compareImages(render, reference, tolerance), tolerance);
    }
}

// A mirror sphere: REFLECTION_MAP texgen per pixel reads every face of a cube map rendered away from the
// origin, bilinear-filtered across face edges and corners (seamless), against the reference's seamless
// filtering, over the pixels the mesh reference marks reliable.
TEST_F(GpuTest, CubeMapPassReflectedByASphereMatchesTheReference) {
    Technique technique = cubeExample();
    technique.name = "cube-reflection";
    technique.passes[0].cube = {.size = 16, .center = {0.3f, -0.2f, 0.1f}};
    Stage& mirror = technique.stages[0];
    mirror.texCoord = {.source = TexCoordSource::ReflectionMap, .evaluation = Evaluation::PerPixel};
    mirror.textureMatrix = glm::mat4(1.0f);
    mirror.sampler =
        SamplerDesc{.magFilter = Filter::Linear, .minFilter = Filter::Linear, .mipMode = MipMode::None};
    const MeshData sphere = makeUvSphere(1.0f, 48, 24);
    const MeshView view{.model = glm::translate(glm::mat4(1.0f), {0.3f, -0.2f, 0.1f}),
                        .camera = {.eye = {0.8f, -3.4f, 1.5f}, .target = {0.3f, -0.2f, 0.1f}},
                        .width = 64,
                        .height = 64};
    for (const auto& c : kForms) {
        const MeshReference reference = referenceTechniqueMesh(technique, sphere, view, referenceOptions(c));
        ASSERT_GT(reference.reliableCoveredCount(), 900u);
        const Image render = renderTechniqueMesh(engine(), technique, c.form, c.precision, sphere, view);
        // Bilinear weights come in steps of 2^-subTexelPrecisionBits: the largest texel difference (the
        // checker contrast, 0.6 before the tint) times two steps, plus the stored precision's rounding.
        const double steps =
            2.0 * std::ldexp(1.0, -static_cast<int>(context().capabilities().subTexelPrecisionBits));
        const double filtering = 255.0 * 0.6 * steps + 0.1;
        const double bound = filtering + storageBound(c);
        const Tolerance tolerance{.maxDiff = bound, .fraction = 0.0, .hardFail = bound};
        expectClose(label("cube-sphere", c),
                    compareImagesMasked(render, reference.image, reference.reliable, tolerance), tolerance);
    }
}

} // namespace
} // namespace texgraph::testing
