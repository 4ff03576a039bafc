// compile() without a device: plans of known techniques against golden text (tests/golden/plans/, changed
// only with ./texgraph test --update-golden), the Graphviz export, and the errors that name the stage or
// pass.
#include "golden.hpp"
#include "plan_limits.hpp"
#include "texgraph/atomic_file.hpp"
#include "texgraph/error.hpp"
#include "texgraph/plan.hpp"
#include "texgraph/technique_json.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace texgraph {
namespace {

using testing::lavapipeLimits;

Technique example(const std::string& file) {
    return readTechniqueFile(std::filesystem::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR) / file);
}

void expectPlanGolden(const std::string& name, const Plan& plan) {
    const auto file = std::filesystem::path(TEXGRAPH_GOLDEN_DIR) / "plans" / (name + ".txt");
    const std::string text = plan.text();
    if (testing::updatingGoldens()) {
        writeFileAtomically(file, std::as_bytes(std::span(text)));
        std::cout << name << ": plan golden written to " << file << "\n";
        return;
    }
    std::ifstream in(file);
    ASSERT_TRUE(in) << "no golden " << file << "; create it on purpose with ./texgraph test --update-golden";
    std::stringstream expected;
    expected << in.rdbuf();
    EXPECT_EQ(text, expected.str()) << "plan of " << name << " changed";
}

struct PlanCase {
    const char* file;
    Form form;
    IntermediatePrecision intermediate;
};

class PlanGolden : public ::testing::TestWithParam<PlanCase> {};

TEST_P(PlanGolden, MatchesItsGoldenText) {
    const auto& [file, form, intermediate] = GetParam();
    const Plan plan = compile(example(file), {.form = form, .intermediate = intermediate}, lavapipeLimits());
    const std::string name = std::filesystem::path(file).stem().string() + "-" + std::string(formName(form)) +
                             "-" + std::string(intermediateName(intermediate));
    expectPlanGolden(name, plan);
}

INSTANTIATE_TEST_SUITE_P(
    Examples, PlanGolden,
    ::testing::Values(
        PlanCase{"extra_pass_ab_plus_cd.json", Form::MultiTexture, IntermediatePrecision::Rgba16F},
        PlanCase{"extra_pass_ab_plus_cd.json", Form::MultiPass, IntermediatePrecision::Rgba8},
        PlanCase{"extra_pass_ab_plus_cd.json", Form::MultiPass, IntermediatePrecision::Rgba16F},
        PlanCase{"light_map_uv1.json", Form::MultiPass, IntermediatePrecision::Rgba8},
        PlanCase{"combine_dot3_rgb.json", Form::MultiPass, IntermediatePrecision::Rgba32F},
        PlanCase{"extra_pass_cube_map.json", Form::MultiTexture, IntermediatePrecision::Rgba16F},
        PlanCase{"extra_pass_cube_map.json", Form::MultiPass, IntermediatePrecision::Rgba8},
        PlanCase{"alpha_to_coverage.json", Form::MultiTexture, IntermediatePrecision::Rgba16F},
        PlanCase{"alpha_to_coverage.json", Form::MultiPass, IntermediatePrecision::Rgba8},
        PlanCase{"framebuffer_passes.json", Form::MultiTexture, IntermediatePrecision::Rgba16F},
        PlanCase{"framebuffer_passes.json", Form::MultiPass, IntermediatePrecision::Rgba8}),
    [](const auto& info) {
        std::string name = std::filesystem::path(info.param.file).stem().string() + "_" +
                           std::string(formName(info.param.form)) + "_" +
                           std::string(intermediateName(info.param.intermediate));
        return name;
    });

// A blended technique's multi-pass form blends the one layer its accumulation kept, and its plan says so:
// a surface that overlaps itself on screen differs from the fused form there, beyond the error bound.
TEST(Plan, BlendingAfterAnAccumulationSaysItBlendsOneLayer) {
    const Plan passes = compile(example("blending.json"), {.form = Form::MultiPass}, lavapipeLimits());
    const auto says = [](const Plan& plan) {
        return std::any_of(plan.notes.begin(), plan.notes.end(), [](const std::string& note) {
            return note.find("one layer is blended") != std::string::npos;
        });
    };
    EXPECT_TRUE(says(passes)) << passes.text();
    EXPECT_FALSE(says(compile(example("blending.json"), {.form = Form::MultiTexture}, lavapipeLimits())));
}

TEST(Plan, DotExportNamesEveryPassAndTarget) {
    const Plan plan =
        compile(example("extra_pass_ab_plus_cd.json"), {.form = Form::MultiPass}, lavapipeLimits());
    const std::string dot = plan.dot();
    EXPECT_EQ(dot.rfind("digraph plan {", 0), 0u);
    for (const auto& pass : plan.passes)
        EXPECT_NE(dot.find(pass.name), std::string::npos) << pass.name;
    EXPECT_NE(dot.find("\"pass:cd\""), std::string::npos);
    EXPECT_NE(dot.find("\"accumulation\""), std::string::npos);
}

TEST(Plan, CubeMapPassesRunFirstInBothFormsAndAreSampledNotInlined) {
    for (Form form : {Form::MultiTexture, Form::MultiPass}) {
        const Plan plan = compile(example("extra_pass_cube_map.json"), {.form = form}, lavapipeLimits());
        ASSERT_GE(plan.passes.size(), 2u);
        EXPECT_EQ(plan.kindOf(plan.passes[0]), PlanTarget::Kind::CubeMap);
        EXPECT_EQ(plan.targetOf(plan.passes[0]).pass, "sky");
        EXPECT_EQ(plan.targetOf(plan.passes[0]).cubeSize, 32u);
        EXPECT_FALSE(plan.passes[0].depth.test); // the box is convex and seen from inside
        for (std::size_t i = 1; i < plan.passes.size(); ++i)
            EXPECT_FALSE(plan.passes[i].program.fusesExtraPasses) << i; // a cube map is never inlined
        EXPECT_EQ(plan.passes[1].reads, std::vector<TargetId>{plan.passes[0].target});
        const std::string dot = plan.dot();
        EXPECT_NE(dot.find("\"cube:sky (6 faces)\" -> p1"), std::string::npos) << dot;
    }
}

TEST(Plan, PassesNoStageReadsAreNotRenderedAndSaySo) {
    Technique technique = example("extra_pass_cube_map.json");
    technique.stages[0].texture = TextureSource{}; // the main chain no longer reads the cube map
    for (Form form : {Form::MultiTexture, Form::MultiPass}) {
        const Plan plan = compile(technique, {.form = form}, lavapipeLimits());
        for (const auto& pass : plan.passes)
            EXPECT_NE(plan.kindOf(pass), PlanTarget::Kind::CubeMap);
        ASSERT_FALSE(plan.notes.empty());
        EXPECT_NE(plan.notes[0].find("\"sky\" is read by no stage"), std::string::npos) << plan.notes[0];
    }
}

TEST(Plan, ASameFragmentPassReadOnlyByACubePassIsInlinedThere) {
    Technique technique = example("extra_pass_cube_map.json");
    ExtraPass tint{.name = "tint", .stages = {Stage{.mode = EnvMode::Replace}}};
    technique.passes.push_back(tint);
    technique.passes[0].stages[1].texture = TextureSource{.kind = TextureSource::Kind::Pass, .pass = "tint"};
    const Plan plan = compile(technique, {.form = Form::MultiPass}, lavapipeLimits());
    ASSERT_EQ(plan.kindOf(plan.passes[0]), PlanTarget::Kind::CubeMap);
    EXPECT_TRUE(plan.passes[0].program.fusesExtraPasses);
    for (const auto& pass : plan.passes)
        EXPECT_NE(plan.kindOf(pass), PlanTarget::Kind::PassResult) << pass.name;
}

TEST(Plan, TargetsAreTypedDescriptionsThatPassesReferByIndex) {
    // A split multi-pass technique: the accumulation owns the depth its scratch and pass results share, and
    // every index a pass holds names a target of the right kind.
    const Plan plan = compile(example("extra_pass_ab_plus_cd.json"), {.form = Form::MultiPass}, lavapipeLimits());
    ASSERT_EQ(plan.targets[kOutputTarget].kind, PlanTarget::Kind::Output);
    const auto accumulation = plan.findTarget(PlanTarget::Kind::Accumulation);
    ASSERT_TRUE(accumulation);
    EXPECT_FALSE(plan.targets[*accumulation].depthFrom);
    for (std::size_t t = 0; t < plan.targets.size(); ++t) {
        const PlanTarget& target = plan.targets[t];
        const bool sharesDepth =
            target.kind == PlanTarget::Kind::Scratch || target.kind == PlanTarget::Kind::PassResult;
        EXPECT_EQ(target.depthFrom.has_value(), sharesDepth) << t;
        if (sharesDepth) EXPECT_EQ(*target.depthFrom, *accumulation) << t;
        EXPECT_EQ(plan.findTarget(target.kind, target.pass), static_cast<TargetId>(t)) << "one target each";
    }
    for (const PlanPass& pass : plan.passes) {
        EXPECT_LT(pass.target, plan.targets.size()) << pass.name;
        for (const TargetId read : pass.reads) {
            EXPECT_LT(read, plan.targets.size()) << pass.name;
            EXPECT_NE(read, pass.target) << pass.name << " reads what it draws into";
        }
    }
    const PlanPass& present = plan.passes.back();
    EXPECT_EQ(present.target, kOutputTarget);
    EXPECT_EQ(present.reads, std::vector<TargetId>{*accumulation});
    // Equal techniques lower to equal plans: the renderer's prepared state is cached by that equality.
    EXPECT_EQ(plan, compile(example("extra_pass_ab_plus_cd.json"), {.form = Form::MultiPass}, lavapipeLimits()));
}

TEST(Plan, MultiPassUsesEqualDepthAfterTheFirstPass) {
    const Plan plan = compile(example("light_map_uv1.json"), {.form = Form::MultiPass}, lavapipeLimits());
    ASSERT_GE(plan.passes.size(), 3u);
    EXPECT_TRUE(plan.passes[0].depth.write);
    EXPECT_EQ(plan.passes[1].depth.function, CompareFunction::Equal);
    EXPECT_FALSE(plan.passes[1].depth.write);
    // MODULATE in the framebuffer is DST_COLOR * source + ZERO.
    EXPECT_EQ(plan.passes[1].blend.srcColor, BlendFactor::DstColor);
    EXPECT_EQ(plan.passes[1].blend.dstColor, BlendFactor::Zero);
}

// Coverage is a property of the multisampled output: only the pass that writes it turns alpha into coverage,
// in every form and also when the fused form splits into runs.
TEST(Plan, AlphaToCoverageIsLoweredOntoThePassThatWritesTheOutput) {
    Technique technique = example("alpha_to_coverage.json");
    technique.stages.resize(3, technique.stages[0]);
    for (const auto& [form, maxSamplers] : {std::pair{Form::MultiTexture, 0u}, std::pair{Form::MultiPass, 0u},
                                            std::pair{Form::MultiTexture, 2u}}) {
        const Plan plan = compile(technique, {.form = form, .maxSamplers = maxSamplers}, lavapipeLimits());
        int covering = 0;
        for (const auto& pass : plan.passes) {
            EXPECT_EQ(pass.alphaToCoverage, pass.target == kOutputTarget) << pass.name;
            covering += pass.alphaToCoverage;
        }
        EXPECT_EQ(covering, 1) << plan.text();
        EXPECT_NE(plan.text().find("coverage: alpha to coverage"), std::string::npos) << plan.text();
        EXPECT_NE(plan.dot().find("alpha to coverage"), std::string::npos);
    }
    technique.alphaTest.alphaToCoverage = false;
    const Plan off = compile(technique, {.form = Form::MultiPass}, lavapipeLimits());
    for (const auto& pass : off.passes)
        EXPECT_FALSE(pass.alphaToCoverage) << pass.name;
    EXPECT_EQ(off.text().find("alpha to coverage"), std::string::npos) << off.text();
}

Technique twoStages() {
    Technique technique;
    technique.name = "t";
    technique.stages.resize(2);
    return technique;
}

void expectCompileError(const Technique& technique, const std::string& fragment) {
    try {
        compile(technique, {}, lavapipeLimits());
        ADD_FAILURE() << "expected an error containing " << fragment;
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

// FRAMEBUFFER passes fold into the fused shader only where the technique's state keeps the nearest fragment
// in the output; otherwise, and in the multi-pass form, they are Output passes of their own, depth EQUAL,
// with their own blending, in the order listed.
TEST(Plan, FramebufferPassesFoldOnlyWhereTheOutputHoldsTheFragment) {
    Technique technique = example("framebuffer_passes.json");
    const Plan folded = compile(technique, {.form = Form::MultiTexture}, lavapipeLimits());
    ASSERT_EQ(folded.passes.size(), 1u) << folded.text();
    EXPECT_EQ(folded.passes[0].program.framebufferPasses, (std::vector<std::string>{"light_map", "decal"}));
    const auto apartFor = [&](Technique changed) {
        const Plan plan = compile(changed, {.form = Form::MultiTexture}, lavapipeLimits());
        EXPECT_EQ(plan.passes.size(), 3u) << plan.text();
        if (plan.passes.size() != 3u) return;
        EXPECT_EQ(plan.passes[1].name, "framebuffer light_map");
        EXPECT_EQ(plan.passes[1].blend.srcColor, BlendFactor::DstColor);
        EXPECT_EQ(plan.passes[1].depth.function, CompareFunction::Equal);
        EXPECT_FALSE(plan.passes[1].depth.write);
        EXPECT_EQ(plan.passes[2].name, "framebuffer decal");
        EXPECT_TRUE(plan.passes[2].program.alphaTest);
        EXPECT_NE(plan.text().find("FRAMEBUFFER passes drawn as passes of their own"), std::string::npos);
    };
    Technique blended = technique;
    blended.blending.enable = true;
    apartFor(blended);
    Technique noDepthWrites = technique;
    noDepthWrites.depth.write = false;
    apartFor(noDepthWrites);
    // Three samplers folded in against a limit of two.
    const Plan limited = compile(technique, {.form = Form::MultiTexture, .maxSamplers = 2}, lavapipeLimits());
    EXPECT_EQ(limited.passes.size(), 3u) << limited.text();
    const Plan passes = compile(technique, {.form = Form::MultiPass}, lavapipeLimits());
    EXPECT_EQ(passes.passes.back().name, "framebuffer decal") << passes.text();
}

TEST(PlanErrors, AStageCannotReadAFramebufferPass) {
    Technique technique = example("framebuffer_passes.json");
    technique.stages[0].texture = {.kind = TextureSource::Kind::Pass, .pass = "decal"};
    try {
        compile(technique, {}, lavapipeLimits());
        ADD_FAILURE() << "reading a FRAMEBUFFER pass compiled";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("FRAMEBUFFER pass"), std::string::npos) << e.what();
    }
}

TEST(PlanErrors, UndefinedCombinationNamesTheStage) {
    Technique technique = twoStages();
    technique.stages[1].texture.baseFormat = BaseFormat::Alpha;
    technique.stages[1].mode = EnvMode::Decal;
    expectCompileError(technique, "stages[1]");
}

TEST(PlanErrors, UnitBeyondTheChain) {
    Technique technique = twoStages();
    technique.stages[1].mode = EnvMode::Combine;
    technique.stages[1].combine.rgb.sources[0] = {SourceKind::TextureUnit, 5};
    expectCompileError(technique, "TEXTURE5");
}

TEST(PlanErrors, UnknownPassAndCycle) {
    Technique technique = twoStages();
    technique.stages[1].texture.kind = TextureSource::Kind::Pass;
    technique.stages[1].texture.pass = "nowhere";
    expectCompileError(technique, "\"nowhere\"");
    technique.stages[1].texture.pass = "a";
    ExtraPass a{.name = "a", .stages = twoStages().stages};
    ExtraPass b{.name = "b", .stages = twoStages().stages};
    a.stages[0].texture.kind = TextureSource::Kind::Pass;
    a.stages[0].texture.pass = "b";
    b.stages[0].texture.kind = TextureSource::Kind::Pass;
    b.stages[0].texture.pass = "a";
    technique.passes = {a, b};
    expectCompileError(technique, "cycle");
}

TEST(PlanErrors, EmptyTechnique) {
    Technique technique;
    expectCompileError(technique, "at least one stage");
}

} // namespace
} // namespace texgraph
