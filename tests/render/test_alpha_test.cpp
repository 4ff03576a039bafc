// The eight alpha-test functions, and the technique's blending over what the target holds, in both forms
// against the reference (a discarded fragment leaves the clear colour).
#include "gpu_test.hpp"
#include "technique_check.hpp"
#include "texgraph/technique_names.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

class AlphaTests : public GpuTest, public ::testing::WithParamInterface<CompareFunction> {};

TEST_P(AlphaTests, DiscardExactlyWhereTheReferenceDoes) {
    Technique technique;
    technique.name = std::string("alpha-") + std::string(compareFunctionName(GetParam()));
    Stage stage;
    // Alphas 0.2 and 200/255; the reference 200/255 makes EQUAL and NOTEQUAL meaningful (exact in 8 bits).
    stage.texture = checkerSource(8, 2, {0.9f, 0.5f, 0.1f, 0.2f}, {0.1f, 0.6f, 0.9f, 200.0f / 255.0f});
    stage.sampler = SamplerDesc::nearest();
    stage.mode = EnvMode::Replace;
    technique.stages = {stage};
    technique.alphaTest = {.function = GetParam(), .reference = 200.0f / 255.0f};
    expectFormsMatchReference(context(), shaders(), technique.name, technique, {.size = 16});
}

INSTANTIATE_TEST_SUITE_P(AllFunctions, AlphaTests,
                         ::testing::Values(CompareFunction::Never, CompareFunction::Less,
                                           CompareFunction::Equal, CompareFunction::LessOrEqual,
                                           CompareFunction::Greater, CompareFunction::NotEqual,
                                           CompareFunction::GreaterOrEqual, CompareFunction::Always),
                         [](const auto& info) { return std::string(compareFunctionName(info.param)); });

} // namespace
} // namespace texgraph::testing
