// Prepare once, record per frame: a plan's later frames make nothing (no preparation, variant, pipeline,
// target, texture or buffer), render the same pixels, take new uniform values, and refuse a technique or
// target of another shape. The multi-pass form combining in the output draws exactly what the accumulation
// and its present pass draw.
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/technique_json.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

Technique example(const std::string& file) {
    return readTechniqueFile(std::filesystem::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR) / file);
}

// The largest difference between two images of one size, in 1/255.
double maxDifference255(const Image& a, const Image& b) {
    EXPECT_EQ(a.pixels.size(), b.pixels.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < std::min(a.pixels.size(), b.pixels.size()); ++i)
        worst = std::max(worst, std::abs(static_cast<double>(a.pixels[i]) - b.pixels[i]) * 255.0);
    return worst;
}

class PreparedExecution : public GpuTest {
protected:
    static constexpr std::uint32_t kSize = 48;
    void SetUp() override {
        GpuTest::SetUp();
        plane_ = std::make_unique<GpuMesh>(context(), makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f}));
        draw = {.mesh = plane_.get()};
        target_ = std::make_unique<RenderTarget>(
            context(), RenderTargetDesc{.width = kSize, .height = kSize, .format = TargetFormat::Rgba8Unorm});
    }
    void TearDown() override {
        plane_.reset();
        target_.reset();
        GpuTest::TearDown();
    }
    const RenderTarget& target() const { return *target_; }

    Image render(TechniqueRenderer& renderer, const Plan& plan, const Technique& technique) {
        renderer.render(plan, technique, std::span(&draw, 1), frame, target(), nullptr,
                        TEXGRAPH_TECHNIQUE_EXAMPLES_DIR);
        return readback(context(), target());
    }

    TechniqueDraw draw;
    const TechniqueFrame frame{.camera = Camera::orthographicOverSquare()};

private:
    std::unique_ptr<GpuMesh> plane_;
    std::unique_ptr<RenderTarget> target_;
};

TEST_F(PreparedExecution, LaterFramesMakeNothingAndDrawTheSamePixels) {
    // A scratch target (INTERPOLATE has no blend form), a cube-map pass, a same-fragment pass, a split.
    const std::pair<const char*, Form> cases[] = {{"combine_interpolate.json", Form::MultiPass},
                                                  {"extra_pass_cube_map.json", Form::MultiPass},
                                                  {"extra_pass_cube_map.json", Form::MultiTexture},
                                                  {"extra_pass_ab_plus_cd.json", Form::MultiPass},
                                                  {"texgen_four_uv_sets.json", Form::MultiTexture}};
    TechniqueRenderer renderer = engine().techniqueRenderer();
    for (const auto& [file, form] : cases) {
        SCOPED_TRACE(file);
        const Technique technique = example(file);
        const Plan plan = compile(technique, {.form = form}, context().capabilities());
        const Image first = render(renderer, plan, technique);
        const TechniqueRendererCounters afterFirst = renderer.counters();
        EXPECT_GE(afterFirst.preparations, 1u);
        Image later;
        for (int frameIndex = 0; frameIndex < 3; ++frameIndex)
            later = render(renderer, plan, technique);
        EXPECT_EQ(renderer.counters(), afterFirst) << "a steady-state frame made something";
        EXPECT_EQ(maxDifference255(first, later), 0.0);
    }
}

TEST_F(PreparedExecution, APreparedTechniqueTakesNewValuesButRefusesAnotherShape) {
    Technique technique = example("combine_modulate.json");
    technique.stages[0].mode = EnvMode::Modulate; // by the primary colour, the material's diffuse
    TechniqueRenderer renderer = engine().techniqueRenderer();
    const Plan plan = compile(technique, {.form = Form::MultiPass}, context().capabilities());
    PreparedTechnique prepared =
        renderer.prepare(plan, technique, target().desc(), TEXGRAPH_TECHNIQUE_EXAMPLES_DIR);
    const TechniqueRendererCounters made = renderer.counters();
    renderer.render(prepared, technique, std::span(&draw, 1), frame, target());
    const Image before = readback(context(), target());
    // The material's diffuse colour is the primary colour PREVIOUS starts from: a uniform.
    Technique brighter = technique;
    brighter.material.diffuse = {0.2f, 0.9f, 0.4f, 1.0f};
    renderer.render(prepared, brighter, std::span(&draw, 1), frame, target());
    const Image after = readback(context(), target());
    EXPECT_EQ(renderer.counters(), made);
    EXPECT_GT(maxDifference255(before, after), 1.0) << "the new material did not reach the shader";
    EXPECT_EQ(
        maxDifference255(after, render(renderer,
                                       compile(brighter, {.form = Form::MultiPass}, context().capabilities()),
                                       brighter)),
        0.0)
        << "a prepared frame with new values differs from a preparation of them";

    Technique longer = technique;
    longer.stages.push_back(longer.stages.back());
    EXPECT_THROW(renderer.render(prepared, longer, std::span(&draw, 1), frame, target()), Error);
    Technique moved = technique;
    moved.stages[0].textureMatrix[3][0] = 0.5f; // the identity was generated away
    EXPECT_THROW(renderer.render(prepared, moved, std::span(&draw, 1), frame, target()), Error);
    const RenderTarget other(context(), {.width = kSize, .height = kSize, .format = TargetFormat::Rgba16F});
    EXPECT_THROW(renderer.render(prepared, technique, std::span(&draw, 1), frame, other), Error);
}

TEST_F(PreparedExecution, IntermediatesAreSharedByPlansOfOneSize) {
    TechniqueRenderer renderer = engine().techniqueRenderer();
    // RGBA16F: A*B + C*D's ADD has no blend form that clamps, so it has a scratch target too.
    const Technique a = example("extra_pass_ab_plus_cd.json"), b = example("combine_interpolate.json");
    render(renderer, compile(a, {.form = Form::MultiPass}, context().capabilities()), a);
    const std::size_t made = renderer.counters().intermediates;
    EXPECT_EQ(made, 3u) << "the accumulation, pass cd's result and the scratch target";
    render(renderer, compile(b, {.form = Form::MultiPass}, context().capabilities()), b);
    EXPECT_EQ(renderer.counters().intermediates, made);
    EXPECT_EQ(renderer.counters().preparations, 2u);
}

TEST_F(PreparedExecution, MultiPassInTheOutputDrawsWhatThePresentPassDraws) {
    TechniqueRenderer renderer = engine().techniqueRenderer();
    for (const char* file : {"combine_modulate.json", "combine_add.json", "alpha_test.json",
                             "light_map_uv1.json", "framebuffer_passes.json"}) {
        SCOPED_TRACE(file);
        const Technique technique = example(file);
        const CompileOptions viaAccumulation{.form = Form::MultiPass,
                                             .intermediate = IntermediatePrecision::Rgba8};
        CompileOptions inOutput = viaAccumulation;
        inOutput.outputStorage = IntermediatePrecision::Rgba8;
        const Plan present = compile(technique, viaAccumulation, context().capabilities());
        const Plan direct = compile(technique, inOutput, context().capabilities());
        EXPECT_EQ(direct.passes.size() + 1, present.passes.size()) << direct.text();
        EXPECT_FALSE(direct.findTarget(PlanTarget::Kind::Accumulation)) << direct.text();
        const Image expected = render(renderer, present, technique);
        EXPECT_EQ(maxDifference255(render(renderer, direct, technique), expected), 0.0) << direct.text();
    }
    // Blending into the target needs the present pass, and the plan says why it kept it.
    const Technique blended = example("blending.json");
    const Plan plan = compile(blended,
                              {.form = Form::MultiPass,
                               .intermediate = IntermediatePrecision::Rgba8,
                               .outputStorage = IntermediatePrecision::Rgba8},
                              context().capabilities());
    EXPECT_TRUE(plan.findTarget(PlanTarget::Kind::Accumulation));
    EXPECT_NE(plan.text().find("the technique blends its result into the target"), std::string::npos)
        << plan.text();
}

} // namespace
} // namespace texgraph::testing
