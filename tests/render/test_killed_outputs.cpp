// Outputs survive a killed run: texgraph-bench and texgraph-bake write each file atomically (a temporary
// file, then a rename), so a run killed in the middle (SIGKILL to it and its children, as a power cut or the
// OOM killer would end it) leaves the previous run's files byte for byte, and a complete set.
#include "run_program.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <thread>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;

// Every regular file directly in `folder`, by name, with its bytes.
std::map<std::string, std::string> contents(const fs::path& folder) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::directory_iterator(folder))
        if (entry.is_regular_file()) {
            std::ifstream in(entry.path(), std::ios::binary);
            files[entry.path().filename().string()] =
                std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        }
    return files;
}

// Waits until `done` holds or `seconds` pass; says which.
template <typename Condition>
bool waitFor(Condition done, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        if (done()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return done();
}

TEST(KilledRuns, TexbenchKilledWhileMeasuringLeavesThePreviousLedger) {
    const auto dir = freshOutputDirectory("killed-texbench");
    const fs::path out = dir / "ledger";
    const auto first =
        runProgram("texgraph-bench", {"--quick", "--only", "large_coordinates", "--out", out.string()});
    ASSERT_EQ(first.exitCode, 0) << first.output;
    const auto before = contents(out);
    ASSERT_TRUE(before.count("ledger.json") && before.count("ledger.csv") && before.count("ledger.png"));

    // The full run this time; killed a second after its first benchmark started (its log is created then).
    StartedProgram second("texgraph-bench", {"--out", out.string()}, dir / "second.log");
    const fs::path childLog = out / "logs" / "texgraph-bench-techniques.log";
    ASSERT_TRUE(waitFor([&] { return fs::exists(childLog); }, 60.0))
        << "the second run never started measuring";
    std::this_thread::sleep_for(std::chrono::seconds(1));
    ASSERT_TRUE(second.running()) << "the second run ended before it could be killed";
    second.kill();
    EXPECT_EQ(contents(out), before) << "the previous ledger, byte for byte";
}

TEST(KilledRuns, TexbakeKilledWhileBakingLeavesThePreviousLightMaps) {
    const auto dir = freshOutputDirectory("killed-texbake");
    const fs::path out = dir / "room";
    const auto first =
        runProgram("texgraph-bake", {"--builtin", "room", "--out", out.string(), "--texels-per-unit", "4"});
    ASSERT_EQ(first.exitCode, 0) << first.output;
    const auto before = contents(out);
    ASSERT_GE(before.size(), 3u);

    // A bake of many seconds (2048-texel atlas, 64 occlusion rays a texel), killed while it traces.
    StartedProgram second("texgraph-bake",
                          {"--builtin", "room", "--out", out.string(), "--atlas-size", "2048",
                           "--texels-per-unit", "64", "--ao", "64"},
                          dir / "second.log");
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    ASSERT_TRUE(second.running()) << "the second bake ended before it could be killed";
    second.kill();
    EXPECT_EQ(contents(out), before) << "the previous light maps and model, byte for byte";
}

} // namespace
} // namespace texgraph::testing
