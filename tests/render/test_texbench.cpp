// texgraph-bench --quick as a user runs it, with validation on in every benchmark it starts: the ledger holds
// every benchmark's techniques with finite times and errors, each technique has a Pareto front, the CSV has
// a line per row, and the plot is a real image. Never a time: the machines are noisy.
#include "run_program.hpp"
#include "texgraph/image_io.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace texgraph::testing {
namespace {

TEST(Texbench, QuickLedgerIsCompleteAndFinite) {
    const auto dir = freshOutputDirectory("texgraph-bench");
    const auto result =
        // From the repository's folder, as its README runs it: the shared models are ../shared from there.
        runProgram("texgraph-bench", {"--quick", "--out", dir.string()}, {{"TEXGRAPH_VALIDATION", "1"}},
                   TEXGRAPH_SOURCE_DIR);
    ASSERT_EQ(result.exitCode, 0) << result.output;
    std::ifstream in(dir / "ledger.json");
    const auto ledger = nlohmann::json::parse(in);
    const auto& rows = ledger.at("rows");
    // The machine it was measured on: the device each benchmark drew with, the processor, the date.
    const auto& machine = ledger.at("machine");
    EXPECT_FALSE(machine.at("devices").empty()) << machine;
    EXPECT_FALSE(machine.at("cpu").get<std::string>().empty()) << machine;
    EXPECT_EQ(machine.at("date").get<std::string>().size(), 10u) << machine;
    std::set<std::string> benchmarks, techniques, withFront, withDefault;
    for (const auto& row : rows) {
        for (const char* key : {"median_ms", "rms_error", "max_error", "spread_ms", "wall_median_ms"})
            ASSERT_TRUE(row.at(key).is_number() && std::isfinite(row.at(key).get<double>()))
                << key << " " << row;
        EXPECT_GE(row.at("median_ms").get<double>(), 0.0);
        EXPECT_GE(row.at("rms_error").get<double>(), 0.0);
        // Every setting is timed on the host's clock too (it cannot be 0: it waits for the device).
        EXPECT_GT(row.at("wall_median_ms").get<double>(), 0.0) << row;
        // PSNR for errors in 1/255 (null for an exact match: JSON has no infinity).
        if (row.at("error_unit") == "1/255" && row.at("rms_error").get<double>() > 0.0)
            EXPECT_TRUE(row.at("psnr_db").is_number()) << row;
        benchmarks.insert(row.at("benchmark").get<std::string>());
        techniques.insert(row.at("technique").get<std::string>());
        if (row.at("pareto").get<bool>()) withFront.insert(row.at("technique").get<std::string>());
        if (row.at("default").get<bool>()) withDefault.insert(row.at("technique").get<std::string>());
        // The precision rescue in the ledger: rebased, the far square is the near one; plainly, it is not.
        const std::string setting = row.at("setting").get<std::string>();
        if (row.at("technique") == "large_coordinates" &&
            setting.find("offset=100000.0") != std::string::npos)
            EXPECT_TRUE(setting.find("rebased=true") != std::string::npos
                            ? row.at("max_error").get<double>() <= 1.0
                            : row.at("max_error").get<double>() > 20.0)
                << setting;
    }
    // texgraph-bench-gl contributes where the OpenGL oracle is built (OSMesa), and is skipped, saying so, where not.
    const bool againstGl = benchmarks.count("texgraph-bench-gl") > 0;
    // texgraph-bench-scenes contributes where the shared glTF models are, and is skipped where not.
    const bool scenes = benchmarks.count("texgraph-bench-scenes") > 0;
    EXPECT_EQ(scenes, std::filesystem::exists(std::filesystem::path(TEXGRAPH_SHARED_DIR) / "assets" / "models"));
    EXPECT_EQ(benchmarks.size(), 11u + (againstGl ? 1u : 0u) + (scenes ? 1u : 0u))
        << "every benchmark program contributes, the combiners and the filters twice";
    if (scenes) {
        // A real scene in every form and intermediate, the multi-texture form its default.
        std::map<std::string, std::set<std::string>> settings;
        for (const auto& row : rows)
            if (row.at("technique").get<std::string>().rfind("gltf_", 0) == 0)
                settings[row.at("technique").get<std::string>()].insert(row.at("setting").get<std::string>());
        EXPECT_EQ(settings.size(), 3u) << "the quick run's three scenes";
        for (const auto& [scene, its] : settings) {
            EXPECT_EQ(its.size(), 4u) << scene << ": multitexture, multipass x rgba8, rgba16f, rgba32f";
            EXPECT_TRUE(withDefault.count(scene)) << scene;
        }
    }
    if (againstGl) EXPECT_TRUE(withDefault.count("vs_gl_modulate2")) << "texgraph's fused form is the default";
    EXPECT_TRUE(benchmarks.count("texgraph-bench-techniques-gallivm=no_aos_sampling")) << "the sampling path";
    EXPECT_TRUE(benchmarks.count("texgraph-bench-filtering-gallivm=no_aos_sampling")) << "the sampling path";
    EXPECT_EQ(withFront, techniques) << "every technique has a Pareto front";
    for (const char* technique : {"environment_mirror", "displacement_torus", "bump_sphere", "alpha_test",
                                  "large_coordinates", "filtering_ground", "bake_bounces", "bake_samples",
                                  "bake_resolution"})
        EXPECT_TRUE(withDefault.count(technique)) << technique << ": its default setting is marked";

    std::ifstream csv(dir / "ledger.csv");
    std::string line;
    std::size_t lines = 0;
    while (std::getline(csv, line))
        ++lines;
    EXPECT_EQ(lines, rows.size() + 1) << "a header and a line per row";
    std::ifstream markdown(dir / "ledger.md");
    const std::string table((std::istreambuf_iterator<char>(markdown)), std::istreambuf_iterator<char>());
    for (const std::string& technique : techniques)
        EXPECT_NE(table.find("| " + technique + " |"), std::string::npos) << technique << " in ledger.md";
    EXPECT_EQ(table.rfind("Measured on ", 0), 0u) << "ledger.md opens with the machine";
    const Image plot = readImage(dir / "ledger.png", ColorSpace::Srgb);
    EXPECT_GT(plot.width, 800);
    EXPECT_GT(plot.height, 600);

    // One technique: only the benchmarks that measure it run, and only its rows are kept.
    const auto one = freshOutputDirectory("texbench-one");
    const auto single =
        runProgram("texgraph-bench", {"--quick", "--only", "large_coordinates", "--out", one.string()},
                   {{"TEXGRAPH_VALIDATION", "1"}});
    ASSERT_EQ(single.exitCode, 0) << single.output;
    std::ifstream oneIn(one / "ledger.json");
    const auto oneLedger = nlohmann::json::parse(oneIn);
    ASSERT_FALSE(oneLedger.at("rows").empty());
    for (const auto& row : oneLedger.at("rows"))
        EXPECT_EQ(row.at("technique"), "large_coordinates") << row;
    EXPECT_FALSE(std::filesystem::exists(one / "logs" / "texgraph-bench-bump.json"))
        << "only its benchmark ran";

    const auto unknown =
        runProgram("texgraph-bench", {"--quick", "--only", "teapot", "--out", (dir / "none").string()});
    EXPECT_EQ(unknown.exitCode, 1) << unknown.output;
    EXPECT_NE(unknown.output.find("teapot"), std::string::npos) << unknown.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "none")) << "nothing written";
    EXPECT_EQ(runProgram("texgraph-bench", {"--quick"}).exitCode, 2) << "--out is required";
}

} // namespace
} // namespace texgraph::testing
