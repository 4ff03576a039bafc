// texgraph-envmap and texgraph-bench-envmap as a user runs them, with validation on: every map kind from the
// closed-form sky and from the scene, per vertex and per pixel, partially reflective; bad arguments and
// files exit as documented and write nothing; the ledger has an entry per map x size x evaluation with finite
// figures that fall with the map's size.
#include "run_program.hpp"
#include "texgraph/image_io.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>

namespace texgraph::testing {
namespace {

const std::map<std::string, std::string> kValidation{{"TEXGRAPH_VALIDATION", "1"}};

// How much the torus's middle differs from the same region of another render, as the mean absolute
// difference of its pixels: the reflection is what changes between the runs, the rest of the scene is fixed.
double middleDifference(const Image& a, const Image& b) {
    double sum = 0.0;
    int count = 0;
    for (int y = a.height * 3 / 8; y < a.height * 5 / 8; ++y)
        for (int x = a.width / 3; x < a.width * 2 / 3; ++x, ++count)
            for (int c = 0; c < 3; ++c)
                sum += std::abs(a.at(x, y, c) - b.at(x, y, c)) / 3.0;
    return sum / count * 255.0;
}

TEST(SampleEnvmap, EveryMapAndSourceDraws) {
    const auto dir = freshOutputDirectory("sample-envmap");
    std::map<std::string, Image> images;
    const std::vector<std::vector<std::string>> runs{
        {"--map", "cube"},
        {"--map", "sphere", "--eval", "vertex"},
        {"--map", "latlong", "--reflectivity", "0.5"},
        {"--map", "paraboloid", "--form", "multipass"},
        {"--map", "cube", "--source", "scene", "--frames", "2"},
        {"--map", "paraboloid", "--source", "scene", "--form", "multipass"}};
    for (const auto& run : runs) {
        std::string name;
        for (const auto& argument : run)
            name += argument.rfind("--", 0) == 0 ? "" : argument + "-";
        const auto out = dir / (name + ".png");
        std::vector<std::string> arguments = run;
        for (const std::string extra : {"--size", "192x144", "--map-size", "32", "--out"})
            arguments.push_back(extra);
        arguments.push_back(out.string());
        const auto result = runProgram("texgraph-envmap", arguments, kValidation);
        ASSERT_EQ(result.exitCode, 0) << result.output;
        EXPECT_EQ(result.output.find("validation"), std::string::npos) << result.output;
        images[name] = readImage(out, ColorSpace::Srgb);
    }
    // The sky and the scene are different worlds in the mirror; the maps of one world nearly agree.
    EXPECT_GT(middleDifference(images["cube-"], images["cube-scene-2-"]), 10.0);
    EXPECT_LT(middleDifference(images["cube-"], images["paraboloid-multipass-"]), 10.0);
    EXPECT_GT(middleDifference(images["cube-"], images["latlong-0.5-"]), 5.0) << "the bricks show through";

    const auto usage = runProgram("texgraph-envmap", {"--map", "octahedral"}, kValidation);
    EXPECT_EQ(usage.exitCode, 2) << usage.output;
    const auto missing = dir / "missing.png";
    const auto bad =
        runProgram("texgraph-envmap", {"--source", (dir / "no-such.hdr").string(), "--out", missing.string()},
                   kValidation);
    EXPECT_EQ(bad.exitCode, 1) << bad.output;
    EXPECT_NE(bad.output.find("no-such.hdr"), std::string::npos) << bad.output;
    EXPECT_FALSE(std::filesystem::exists(missing));
}

TEST(BenchEnvmap, TheLedgerMeasuresEveryMapSizeAndEvaluation) {
    const auto dir = freshOutputDirectory("bench-envmap");
    const auto json = dir / "ledger.json";
    const auto result = runProgram("texgraph-bench-envmap",
                                   {"--size", "96x96", "--error-size", "128x128", "--frames", "2", "--sizes",
                                    "16", "64", "--json", json.string()},
                                   kValidation);
    ASSERT_EQ(result.exitCode, 0) << result.output;
    std::ifstream in(json);
    const auto ledger = nlohmann::json::parse(in);
    ASSERT_EQ(ledger["results"].size(), 4u * 2u * 2u);
    std::map<std::string, double> rms; // map/size/evaluation
    for (const auto& entry : ledger["results"]) {
        for (const char* key : {"median_ms", "rms_error_255", "max_error_255", "cpu_make_ms",
                                "gpu_convert_from_cube_ms", "solid_angle_largest_over_smallest"})
            EXPECT_TRUE(entry[key].is_number() && std::isfinite(entry[key].get<double>()))
                << key << " " << entry;
        rms[entry["map"].get<std::string>() + "/" + std::to_string(entry["map_size"].get<int>()) + "/" +
            entry["evaluation"].get<std::string>()] = entry["rms_error_255"];
    }
    for (const std::string map : {"CUBE", "SPHERE", "LAT_LONG", "DUAL_PARABOLOID"})
        EXPECT_LT(rms[map + "/64/PER_PIXEL"], rms[map + "/16/PER_PIXEL"])
            << map << ": finer maps come closer";
    EXPECT_EQ(ledger["scene_captures"].size(), 2u);
}

} // namespace
} // namespace texgraph::testing
