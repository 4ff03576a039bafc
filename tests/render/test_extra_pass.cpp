// A*B + C*D: the lecture's question. The extra pass "cd" is inlined by the fused form and rendered into its
// own intermediate target by the multi-pass form; both agree with the reference at every precision.
#include "gpu_test.hpp"
#include "technique_check.hpp"
#include "texgraph/technique_json.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

// The example A*B + C*D with nearest, unmipped textures, for a quad that shows two pixels per texel: exact
// texels everywhere.
Technique abPlusCdOnExactTexels() {
    Technique technique = readTechniqueFile(std::filesystem::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR) /
                                            "extra_pass_ab_plus_cd.json");
    for (auto* stages : {&technique.stages, &technique.passes.at(0).stages})
        for (auto& stage : *stages) {
            stage.sampler = SamplerDesc::nearest(Wrap::Repeat);
            stage.texture.mipmaps = false;
            if (stage.texture.kind == TextureSource::Kind::Procedural) stage.texture.procedural.size = 8;
        }
    return technique;
}

// The example's textures are sRGB: the device decodes 8-bit sRGB within 0.33/255 of the double-precision
// decode (measured), so the float forms get 0.5/255 here instead of float rounding alone.
FormBounds abPlusCdBounds() {
    FormBounds bounds;
    bounds.fused = bounds.multipass32 = 0.5;
    return bounds;
}

TEST_F(GpuTest, AbPlusCdMatchesTheReferenceInEveryForm) {
    expectFormsMatchReference(engine(), "abcd", abPlusCdOnExactTexels(), {.size = 16}, abPlusCdBounds());
}

// A pass's name and a technique's are any strings: a space or a line break in them (which would end a GLSL
// comment, and is no identifier) changes nothing in either form.
TEST_F(GpuTest, PassAndTechniqueNamesAreAnyStrings) {
    Technique technique = abPlusCdOnExactTexels();
    const std::string name = "c times d\nvec4 notCode;";
    for (auto& stage : technique.stages)
        if (stage.texture.kind == TextureSource::Kind::Pass) stage.texture.pass = name;
    technique.passes.at(0).name = name;
    technique.name = "a b plus c d\n#error not code";
    expectFormsMatchReference(engine(), "abcd-names", technique, {.size = 16}, abPlusCdBounds());
}

TEST_F(GpuTest, EveryExampleTechniqueCompilesInBothForms) {
    for (const auto& entry : std::filesystem::directory_iterator(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR)) {
        if (entry.path().extension() != ".json") continue;
        const Technique technique = readTechniqueFile(entry.path());
        for (auto form : {Form::MultiTexture, Form::MultiPass}) {
            const Plan plan = compile(technique, {.form = form}, context().capabilities());
            EXPECT_FALSE(plan.passes.empty()) << entry.path().filename();
        }
    }
}

} // namespace
} // namespace texgraph::testing
