// texgraph-bump, texgraph-displacement, texgraph-bench-bump and texgraph-bench-displacement as a user runs
// them, with validation on: every variant and height draws in both forms, a bad variant is a usage error, and
// the benchmark's ledger has an entry per surface x variant x storage with finite figures that say what the
// variants are known to do.
#include "image_compare.hpp"
#include "run_program.hpp"
#include "texgraph/image_io.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>

namespace texgraph::testing {
namespace {

const std::map<std::string, std::string> kValidation{{"TEXGRAPH_VALIDATION", "1"}};

TEST(SampleBump, EveryVariantDrawsTheSameInBothForms) {
    const auto dir = freshOutputDirectory("sample-bump");
    // Each variant in both forms, the height formats shared out among them (every run is a second of CI).
    const std::pair<std::string, std::string> cases[] = {
        {"precomputed", "rg8"}, {"forward", "rg16f"}, {"central", "rg32f"}, {"normalmap", "rg8"}};
    for (const auto& [variant, format] : cases) {
        std::vector<Image> images;
        for (const std::string form : {"multitexture", "multipass"}) {
            const auto out = dir / (variant + "-" + format + "-" + form + ".png");
            const auto result = runProgram("texgraph-bump",
                                           {"--variant", variant, "--height-format", format, "--form", form,
                                            "--size", "180x120", "--out", out.string()},
                                           kValidation);
            ASSERT_EQ(result.exitCode, 0) << result.output;
            EXPECT_EQ(result.output.find("validation"), std::string::npos) << result.output;
            images.push_back(readImage(out, ColorSpace::Srgb));
        }
        const Tolerance sameImage{.maxDiff = 1.0, .fraction = 0.0, .hardFail = 1.0};
        const auto stats = compareImages(images[1], images[0], sameImage);
        EXPECT_TRUE(judge(stats, sameImage).pass) << variant << " " << format << ": " << stats.describe();
    }
    const auto bad = runProgram("texgraph-bump", {"--variant", "blinn"}, kValidation);
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
}

// The height is in [0, 1] and moves the surface outwards only: the displaced torus covers every pixel the
// bump-mapped one does, and more along its outline (the bumps bump mapping cannot show), in both forms.
TEST(SampleDisplacement, TheDisplacedSilhouetteContainsTheBumpedOne) {
    const auto dir = freshOutputDirectory("sample-displacement");
    std::map<std::string, int> gained;
    for (const std::string form : {"tessellation", "cpu"}) {
        const auto out = dir / (form + ".png");
        const auto result =
            runProgram("texgraph-displacement",
                       {"--displacement", form, "--level", "4", "--size", "384x128", "--out", out.string()},
                       kValidation);
        ASSERT_EQ(result.exitCode, 0) << result.output;
        EXPECT_EQ(result.output.find("validation"), std::string::npos) << result.output;
        std::smatch match;
        ASSERT_TRUE(std::regex_search(
            result.output, match,
            std::regex(R"(silhouettes: ([0-9]+) pixels covered only by the displaced torus, ([0-9]+) only)")))
            << result.output;
        gained[form] = std::stoi(match[1].str());
        EXPECT_GT(gained[form], 100) << result.output;
        EXPECT_EQ(std::stoi(match[2].str()), 0) << result.output;
        EXPECT_TRUE(std::filesystem::exists(out));
    }
    EXPECT_NEAR(gained["tessellation"], gained["cpu"], 0.05 * gained["cpu"]) << "the same surface";
}

// Both forms at every level, with finite figures that say what they are known to do: the drawn surface comes
// closer to the exact one with the level, down to the base mesh's floor, the same in both forms.
TEST(BenchDisplacement, LedgerHasBothFormsAtEveryLevel) {
    const auto dir = freshOutputDirectory("bench-displacement");
    const auto json = dir / "ledger.json";
    const auto result = runProgram("texgraph-bench-displacement",
                                   {"--size", "64x64", "--error-size", "128x128", "--frames", "2", "--levels",
                                    "1", "2", "4", "8", "--json", json.string()},
                                   kValidation);
    ASSERT_EQ(result.exitCode, 0) << result.output;
    EXPECT_EQ(result.output.find("validation"), std::string::npos) << result.output;
    std::cout << result.output;
    std::ifstream in(json);
    const auto ledger = nlohmann::json::parse(in);
    std::map<std::string, std::vector<double>> rms; // per form, in level order
    for (const auto& entry : ledger.at("results")) {
        EXPECT_TRUE(std::isfinite(entry.at("median_ms").get<double>())) << entry.dump();
        EXPECT_EQ(entry.at("non_finite_pixels").get<int>(), 0) << entry.dump();
        EXPECT_GT(entry.at("pixels_compared").get<int>(), 1000) << entry.dump();
        rms[entry.at("form").get<std::string>()].push_back(entry.at("rms_distance").get<double>());
    }
    const double floor = ledger.at("floor_rms_distance").get<double>();
    for (const char* form : {"tessellation", "cpu"}) {
        ASSERT_EQ(rms[form].size(), 4u) << form;
        for (std::size_t i = 1; i < 4; ++i)
            EXPECT_LE(rms[form][i], rms[form][i - 1] * 1.01) << form << " " << i;
        EXPECT_GT(rms[form][0], 1.2 * rms[form][3]) << form << ": level 1 misses the bumps";
        EXPECT_LT(rms[form][3], 1.3 * floor + 1e-4) << form;
    }
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_NEAR(rms["tessellation"][i], rms["cpu"][i], 0.1 * rms["cpu"][i]) << "level " << (1 << i);
}

TEST(BenchBump, LedgerHasEverySurfaceVariantAndStorage) {
    const auto dir = freshOutputDirectory("bench-bump");
    const auto json = dir / "ledger.json";
    const auto result =
        runProgram("texgraph-bench-bump",
                   {"--size", "64x64", "--error-size", "128x128", "--frames", "2", "--json", json.string()},
                   kValidation);
    ASSERT_EQ(result.exitCode, 0) << result.output;
    EXPECT_EQ(result.output.find("validation"), std::string::npos) << result.output;
    std::cout << result.output;
    std::ifstream in(json);
    const auto ledger = nlohmann::json::parse(in);
    std::map<std::string, double> rms; // "surface variant storage"
    for (const auto& entry : ledger.at("results")) {
        EXPECT_TRUE(std::isfinite(entry.at("median_ms").get<double>())) << entry.dump();
        for (const char* key : {"max_error_degrees", "mean_error_degrees", "rms_error_degrees"})
            EXPECT_TRUE(std::isfinite(entry.at(key).get<double>())) << key << " in " << entry.dump();
        EXPECT_EQ(entry.at("non_finite_pixels").get<int>(), 0) << entry.dump();
        EXPECT_GT(entry.at("pixels_compared").get<int>(), 1000) << entry.dump();
        const std::string storage =
            entry.at("storage").is_null() ? "-" : entry.at("storage").get<std::string>();
        rms[entry.at("technique").get<std::string>() + " " + entry.at("variant").get<std::string>() + " " +
            storage] = entry.at("rms_error_degrees").get<double>();
    }
    EXPECT_EQ(rms.size(), 3u * 13u) << "3 surfaces x (no bump + 4 variants x 3 storages)";
    for (const char* surface : {"bump_plane", "bump_sphere", "bump_torus"}) {
        const std::string s = surface;
        // Bumps that matter (several degrees), which every variant mostly recovers.
        EXPECT_GT(rms[s + " NONE -"], 5.0) << s;
        EXPECT_LT(rms[s + " PRECOMPUTED RG16F"], 0.2 * rms[s + " NONE -"]) << s;
        EXPECT_LT(rms[s + " CENTRAL_DIFFERENCE RG32F"], rms[s + " FORWARD_DIFFERENCE RG32F"]) << s;
    }
    // A normal map is made for one uv length: exact on the plane, off where the sphere and torus stretch.
    EXPECT_LT(rms["bump_plane NORMAL_MAP RG32F"], 0.05 * rms["bump_plane NONE -"]);
    EXPECT_GT(rms["bump_torus NORMAL_MAP RG32F"], 5.0 * rms["bump_torus PRECOMPUTED RG32F"]);
}

} // namespace
} // namespace texgraph::testing
