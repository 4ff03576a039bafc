// Form::Auto: the choice is measured on the device, limited by the accuracy asked, and remembered.
#include "gpu_test.hpp"
#include "run_program.hpp"
#include "technique_check.hpp"
#include "texgraph/gpu/auto_form.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

Technique twoUnits() {
    Technique technique;
    technique.name = "auto";
    for (int i = 0; i < 2; ++i) {
        Stage stage;
        stage.texture = checkerSource(16, 2 + 2 * i, {0.9f, 0.6f, 0.3f, 1.0f}, {0.2f, 0.4f, 0.8f, 1.0f});
        stage.mode = EnvMode::Modulate;
        technique.stages.push_back(stage);
    }
    return technique;
}

TEST_F(GpuTest, AutoMeasuresBothFormsAndRemembersTheChoice) {
    const auto cacheFile = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / "auto-form-test.json";
    std::filesystem::remove(cacheFile);
    const Technique technique = twoUnits();
    const GpuMesh plane(context(), makePlane(1.0f, {0, 0}, {1, 1}));
    TechniqueRenderer renderer = engine().techniqueRenderer();
    const RenderTarget target(context(), {.width = 64, .height = 64, .format = TargetFormat::Rgba8Srgb});
    const TechniqueDraw draw{.mesh = &plane};
    const TechniqueFrame frame{.camera = Camera::orthographicOverSquare()};
    const AutoFormRequest request{.intermediate = IntermediatePrecision::Rgba16F, .frames = 3, .cacheFile = cacheFile};
    const auto first = chooseFormByMeasurement(context(), renderer, technique, std::span(&draw, 1), frame, target, request);
    std::cout << "AUTO: " << formName(first.form) << ": " << first.why << "\n";
    EXPECT_FALSE(first.fromCache);
    EXPECT_GT(first.multiTextureMs, 0.0);
    EXPECT_GT(first.multiPassMs, 0.0);
    EXPECT_EQ(first.form, first.multiPassMs < first.multiTextureMs ? Form::MultiPass : Form::MultiTexture);
    ASSERT_TRUE(std::filesystem::exists(cacheFile));
    const auto second = chooseFormByMeasurement(context(), renderer, technique, std::span(&draw, 1), frame, target, request);
    EXPECT_TRUE(second.fromCache);
    EXPECT_EQ(second.form, first.form);

    // RGBA8 storage of two stages may add 1/255: asked for 0.5/255, only the fused form qualifies.
    AutoFormRequest strict = request;
    strict.intermediate = IntermediatePrecision::Rgba8;
    strict.maxError255 = 0.5;
    strict.cacheFile.clear();
    const auto accurate = chooseFormByMeasurement(context(), renderer, technique, std::span(&draw, 1), frame, target, strict);
    EXPECT_EQ(accurate.form, Form::MultiTexture);
    EXPECT_EQ(accurate.multiPassMs, 0.0);
    EXPECT_NE(accurate.why.find("more than"), std::string::npos) << accurate.why;
}

TEST(GraphPrograms, UndefinedCombinationInAGraphIsAnErrorNamingTheStage) {
    const auto dir = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / "programs-undefined-graph";
    std::filesystem::create_directories(dir);
    const auto graph = dir / "decal-alpha.json";
    std::ofstream(graph) << R"({"stages": [{}, {"texture": {"procedural": {}, "baseFormat": "ALPHA"}, "mode": "DECAL"}]})";
    const auto result = runProgram("texgraph-multitexture", {"--graph", graph.string(), "--out", (dir / "x.png").string()});
    EXPECT_EQ(result.exitCode, 1) << result.output;
    EXPECT_NE(result.output.find("stages[1]"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("decal-alpha.json"), std::string::npos) << result.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

} // namespace
} // namespace texgraph::testing
