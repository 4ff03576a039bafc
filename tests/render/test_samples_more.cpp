// The technique samples and the benchmark as a user runs them, with validation on: they exit 0, write an
// image that is not blank and report no validation message; texgraph-multitexture renders every procedural
// example technique and names a missing or malformed file; the benchmark writes JSON with an entry per
// technique and form; texgraph-quake3's two forms agree within 1/255 through an RGBA32F intermediate.
#include "run_program.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/technique_json.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

namespace texgraph::testing {
namespace {

const std::map<std::string, std::string> kValidation{{"TEXGRAPH_VALIDATION", "1"}};

class SamplesMore : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ =
            std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) /
            ("samples-more-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }

    // Runs `program` with validation on and expects exit 0 and no validation message.
    ProgramResult runClean(const std::string& program, const std::vector<std::string>& arguments) {
        const auto result = runProgram(program, arguments, kValidation);
        EXPECT_EQ(result.exitCode, 0) << result.output;
        EXPECT_EQ(result.output.find("validation error"), std::string::npos) << result.output;
        EXPECT_EQ(result.output.find("validation warning"), std::string::npos) << result.output;
        return result;
    }

    std::filesystem::path dir_;
};

// The image exists and channel 0 takes more than 16 distinct values (not blank, not one flat colour).
void expectNotBlank(const std::filesystem::path& path) {
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    const Image image = readImage(path, ColorSpace::Srgb);
    std::set<float> values;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            values.insert(image.at(x, y, 0));
    EXPECT_GT(values.size(), 16u) << path << " looks blank";
}

bool usesOnlyProceduralTextures(const Technique& technique) {
    auto procedural = [](const std::vector<Stage>& stages) {
        return std::none_of(stages.begin(), stages.end(),
                            [](const Stage& s) { return s.texture.kind == TextureSource::Kind::File; });
    };
    return procedural(technique.stages) &&
           std::all_of(technique.passes.begin(), technique.passes.end(),
                       [&](const ExtraPass& pass) { return procedural(pass.stages); });
}

TEST_F(SamplesMore, TexgenDrawsTheTorusSheet) {
    const auto out = dir_ / "texgen.png";
    runClean("texgraph-texgen", {"--size", "320x128", "--out", out.string()});
    expectNotBlank(out);
}

TEST_F(SamplesMore, MultitextureDrawsTheBuiltInTechniqueAndPrintsItsPlan) {
    const auto out = dir_ / "multitexture.png";
    const auto result = runClean("texgraph-multitexture", {"--size", "64x64", "--out", out.string()});
    expectNotBlank(out);
    EXPECT_NE(result.output.find("plan \""), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("main stages 0 1"), std::string::npos) << "two stages: " << result.output;
}

TEST_F(SamplesMore, MultitextureRendersEveryProceduralExample) {
    // One run with every example as a tile keeps this short; an undefined combination would be marked.
    std::vector<std::string> arguments{"--size", "384x384", "--out", (dir_ / "examples.png").string(),
                                       "--graph"};
    int examples = 0;
    for (const auto& entry : std::filesystem::directory_iterator(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR)) {
        if (entry.path().extension() != ".json") continue;
        if (!usesOnlyProceduralTextures(readTechniqueFile(entry.path()))) continue;
        arguments.push_back(entry.path().string());
        ++examples;
    }
    ASSERT_GT(examples, 20);
    const auto result = runClean("texgraph-multitexture", arguments);
    EXPECT_EQ(result.output.find("marked, not drawn"), std::string::npos)
        << "no example asks for an undefined combination: " << result.output;
    EXPECT_NE(result.output.find("(" + std::to_string(examples) + " techniques"), std::string::npos)
        << result.output;
    expectNotBlank(dir_ / "examples.png");
}

// The mean of channel 0 over the image.
double meanRed(const std::filesystem::path& path) {
    const Image image = readImage(path, ColorSpace::Srgb);
    double sum = 0.0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            sum += image.at(x, y, 0);
    return sum / (image.width * image.height);
}

// Any technique file drawn as a user sets it up: on a sphere or a torus seen from a chosen eye, lit by a
// chosen light, into an 8-bit UNORM target (the values as a GL framebuffer holds them) or an sRGB one.
TEST_F(SamplesMore, MultitextureSetsUpGeometryCameraLightAndTarget) {
    const auto graph = std::filesystem::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR) / "lighting_per_vertex.json";
    const auto srgb = dir_ / "sphere-srgb.png", unorm = dir_ / "sphere-unorm.png";
    const std::vector<std::string> scene{"--size",  "96x96",   "--graph",    graph.string(), "--geometry",
                                         "sphere",  "--eye",   "0,-3.5,1.2", "--look-at",    "0,0,0.1",
                                         "--light", "-1,-1,1", "--ambient",  "0.3"};
    auto arguments = scene;
    arguments.insert(arguments.end(), {"--out", srgb.string()});
    runClean("texgraph-multitexture", arguments);
    arguments = scene;
    arguments.insert(arguments.end(), {"--target", "unorm", "--out", unorm.string()});
    runClean("texgraph-multitexture", arguments);
    expectNotBlank(srgb);
    expectNotBlank(unorm);
    // The same linear colours stored without the sRGB encoding read darker.
    EXPECT_LT(meanRed(unorm), meanRed(srgb) - 0.02);
    // The light from the other side darkens the side the camera sees.
    const auto behind = dir_ / "sphere-lit-from-behind.png";
    arguments = scene;
    arguments[scene.size() - 3] = "1,1,-1";
    arguments.insert(arguments.end(), {"--out", behind.string()});
    runClean("texgraph-multitexture", arguments);
    EXPECT_LT(meanRed(behind), meanRed(srgb) - 0.02);
    const auto torus = dir_ / "torus.png";
    runClean("texgraph-multitexture", {"--size", "96x96", "--geometry", "torus", "--out", torus.string()});
    expectNotBlank(torus);
    const auto refused =
        runProgram("texgraph-multitexture", {"--geometry", "cube", "--out", (dir_ / "x.png").string()});
    EXPECT_EQ(refused.exitCode, 2) << refused.output;
}

TEST_F(SamplesMore, MultitextureNamesAMissingOrMalformedGraph) {
    const auto missing = (dir_ / "no-such-technique.json").string();
    const auto out = dir_ / "out.png";
    auto result =
        runProgram("texgraph-multitexture", {"--graph", missing, "--out", out.string()}, kValidation);
    EXPECT_EQ(result.exitCode, 1) << result.output;
    EXPECT_NE(result.output.find(missing), std::string::npos) << result.output;

    const auto malformed = dir_ / "malformed.json";
    std::ofstream(malformed) << R"({"stages": [{"mode": "MODULTE"}]})";
    result = runProgram("texgraph-multitexture", {"--graph", malformed.string(), "--out", out.string()},
                        kValidation);
    EXPECT_EQ(result.exitCode, 1) << result.output;
    EXPECT_NE(result.output.find(malformed.string()), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("MODULTE"), std::string::npos) << result.output;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(SamplesMore, Quake3BothFormsAgreeThroughRgba32f) {
    const auto rgba8 = dir_ / "quake3-rgba8.png";
    auto result = runClean("texgraph-quake3", {"--size", "192x64", "--out", rgba8.string()});
    expectNotBlank(rgba8);
    EXPECT_NE(result.output.find("multipass (requested multipass)"), std::string::npos) << result.output;

    const auto rgba32f = dir_ / "quake3-rgba32f.png";
    result = runClean("texgraph-quake3",
                      {"--size", "192x64", "--intermediate", "rgba32f", "--out", rgba32f.string()});
    expectNotBlank(rgba32f);
    std::smatch match;
    ASSERT_TRUE(std::regex_search(result.output, match,
                                  std::regex(R"(max difference [^:]*rgba32f: ([0-9.e+-]+)/255)")))
        << result.output;
    EXPECT_LE(std::stod(match[1].str()), 1.0) << result.output;
}

TEST_F(SamplesMore, BenchmarkWritesAnEntryPerTechniqueAndForm) {
    const auto json = dir_ / "out.json";
    const auto result =
        runClean("texgraph-bench-techniques",
                 {"--frames", "2", "--size", "64x64", "--error-size", "32x32", "--json", json.string()});
    EXPECT_NE(result.output.find("32x32"), std::string::npos) << "says where the error is measured";
    ASSERT_TRUE(std::filesystem::exists(json));
    std::ifstream in(json);
    const auto document = nlohmann::json::parse(in);
    std::set<std::pair<std::string, std::string>> seen;
    for (const auto& entry : document.at("results")) {
        seen.emplace(entry.at("technique").get<std::string>(), entry.at("form").get<std::string>());
        EXPECT_GT(entry.at("median_ms").get<double>(), 0.0) << entry.dump();
        EXPECT_GE(entry.at("max_error_255").get<double>(), entry.at("mean_error_255").get<double>());
        EXPECT_EQ(entry.at("frame_ms").size(), 2u);
        if (entry.at("form") == "multipass" && entry.at("intermediate") == "rgba8") {
            EXPECT_TRUE(entry.contains("max_error_quantized_255")) << entry.dump();
        }
    }
    for (const char* technique : {"modulate2", "ab_plus_cd", "quake3", "dot3", "chain4"})
        for (const char* form : {"multitexture", "multipass"})
            EXPECT_TRUE(seen.count({technique, form})) << technique << " " << form;
    EXPECT_EQ(document.at("ratios").size(), 15u) << "5 techniques x 3 intermediates";
}

} // namespace
} // namespace texgraph::testing
