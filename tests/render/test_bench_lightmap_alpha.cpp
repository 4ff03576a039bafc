// texgraph-bench-lightmap and texgraph-bench-alpha as a user runs them, small and with validation on: each
// writes a ledger with one entry per setting, every figure finite, and the figures say what the techniques
// are known to do. Times are checked only for being there: the machines are too noisy to judge them.
#include "run_program.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>

namespace texgraph::testing {
namespace {

void expectFiniteEntry(const nlohmann::json& entry) {
    for (const char* key : {"median_ms", "max_error_255", "mean_error_255", "rms_error_255"}) {
        ASSERT_TRUE(entry.at(key).is_number()) << key << " in " << entry.dump();
        EXPECT_TRUE(std::isfinite(entry.at(key).get<double>())) << key << " in " << entry.dump();
    }
    EXPECT_GE(entry.at("median_ms").get<double>(), 0.0) << entry.dump();
    EXPECT_GE(entry.at("max_error_255").get<double>(), entry.at("rms_error_255").get<double>())
        << entry.dump();
    EXPECT_GE(entry.at("rms_error_255").get<double>(), entry.at("mean_error_255").get<double>())
        << entry.dump();
}

TEST(BenchLightmap, LedgerHasEveryResolutionAndFormAndErrorFallsWithResolution) {
    const auto ledger = runBenchmark("texgraph-bench-lightmap",
                                     {"--resolutions", "2,8", "--floor-size", "128x128", "--forms-resolution",
                                      "4", "--room-size", "96x64", "--error-size", "96x64"});
    ASSERT_TRUE(ledger.contains("results"));
    std::map<double, double> rmsByResolution;
    std::map<std::string, int> forms;
    for (const auto& entry : ledger.at("results")) {
        expectFiniteEntry(entry);
        if (entry.at("technique") == "lightmap_resolution" && entry.at("form") == "multitexture")
            rmsByResolution[entry.at("texels_per_unit").get<double>()] =
                entry.at("rms_error_255").get<double>();
        if (entry.at("technique") == "lightmap_form") {
            ++forms[entry.at("form").get<std::string>()];
            // Every form of one description, measured against the two-stage reference. Multi-texture and
            // the float multi-pass forms agree with it within bilinear filtering's allowance; pre-lighting
            // loses the bricks' detail and is further off, which is what the ledger shows.
            if (entry.at("form") == "multitexture" || entry.at("intermediate") == "rgba32f")
                EXPECT_LT(entry.at("rms_error_255").get<double>(), 1.0) << entry.dump();
        }
    }
    ASSERT_EQ(rmsByResolution.size(), 2u);
    EXPECT_LT(rmsByResolution.at(8.0), 0.75 * rmsByResolution.at(2.0)) << "four times the texels per metre";
    EXPECT_EQ(forms["multitexture"], 1);
    EXPECT_EQ(forms["multipass"], 3) << "one per intermediate";
    EXPECT_GE(forms["prelit"], 1);
}

TEST(BenchAlpha, LedgerHasEverySettingAndMsaaAloneLeavesTheAlphaTest) {
    const auto ledger = runBenchmark("texgraph-bench-alpha", {"--size", "192x128"});
    ASSERT_TRUE(ledger.contains("results"));
    std::map<std::tuple<std::string, int, std::string>, double> rms;
    for (const auto& entry : ledger.at("results")) {
        expectFiniteEntry(entry);
        rms[{entry.at("technique").get<std::string>(), entry.at("msaa_samples").get<int>(),
             entry.at("mips").get<std::string>()}] = entry.at("rms_error_255").get<double>();
    }
    EXPECT_EQ(rms.size(), 10u);
    // Multisampling alone leaves the alpha test as it is: the test discards whole fragments, and the quads'
    // own edges, the only geometric ones, are transparent.
    const double testSingle = rms[{"alpha_test", 1, "plain"}], testMsaa = rms[{"alpha_test", 4, "plain"}];
    EXPECT_NEAR(testMsaa, testSingle, 0.02 * testSingle);
    // Alpha-to-coverage does change the picture: alpha becomes a share of each pixel's samples.
    const double coverage = rms[{"alpha_coverage", 4, "plain"}];
    EXPECT_GT(std::abs(coverage - testMsaa), 0.1);
    // Sharpened at the test's edge, the coverage is the share of each pixel the cut-out covers, which is
    // what the supersampled reference measures: closer than the test and than plain alpha-to-coverage.
    const double sharpened = rms[{"alpha_sharpened", 4, "plain"}];
    EXPECT_LT(sharpened, 0.85 * testSingle);
    EXPECT_LT(sharpened, coverage);
    const auto& plain = ledger.at("coverage_per_level").at("plain");
    const auto& preserving = ledger.at("coverage_per_level").at("preserving");
    ASSERT_EQ(plain.size(), preserving.size());
    ASSERT_GE(plain.size(), 5u);
    // Coverage-preserving mip maps keep level 0's share of passing texels where plain ones lose it.
    const double level0 = plain[0].get<double>();
    EXPECT_NEAR(preserving[4].get<double>(), level0, 0.05);
    EXPECT_LT(plain[4].get<double>(), preserving[4].get<double>());
}

} // namespace
} // namespace texgraph::testing
