// texgraph-bench-filtering as a user runs it, small and with validation on: one entry per filter, mip and
// MSAA setting (and per anisotropy the device offers), every figure finite, and the figures say what filters
// are known to do against the 4x4-supersampled render: without a mip chain the distant ground aliases, far
// from it; trilinear filtering comes several times closer. Never a time.
#include "run_program.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <map>

namespace texgraph::testing {
namespace {

TEST(BenchFiltering, LedgerHasEveryFilterAndMipChainsBeatAliasing) {
    const auto ledger =
        runBenchmark("texgraph-bench-filtering", {"--size", "128x64", "--error-size", "128x64"});
    ASSERT_TRUE(ledger.contains("results"));
    std::map<std::string, double> rms;
    for (const auto& entry : ledger.at("results")) {
        for (const char* key : {"median_ms", "wall_median_ms", "max_error_255", "rms_error_255"})
            ASSERT_TRUE(entry.at(key).is_number() && std::isfinite(entry.at(key).get<double>()))
                << key << " in " << entry.dump();
        const std::string setting = entry.at("filter").get<std::string>() + "/" +
                                    entry.at("mips").get<std::string>() + "/" +
                                    std::to_string(entry.at("anisotropy").get<double>()) + "/" +
                                    std::to_string(entry.at("msaa_samples").get<int>());
        rms[setting] = entry.at("rms_error_255").get<double>();
    }
    const double maxAnisotropy = ledger.at("max_anisotropy").get<double>();
    std::size_t expected = 6;
    for (const double a : {2.0, 4.0, 8.0, 16.0})
        expected += a <= maxAnisotropy ? 1 : 0;
    EXPECT_EQ(rms.size(), expected) << "every setting once";
    const double aliased = rms.at("nearest/off/1.000000/1");
    const double trilinear = rms.at("trilinear/linear/1.000000/1");
    EXPECT_GT(aliased, 2.0 * trilinear) << "a mip chain removes most of the aliasing";
    EXPECT_LT(rms.at("bilinear/nearest/1.000000/1"), rms.at("bilinear/off/1.000000/1"));
}

} // namespace
} // namespace texgraph::testing
