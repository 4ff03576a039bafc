// One command-line convention for every program: a usage error (an unknown option, a bad size) exits 2
// with one line that names what is wrong and points to --help, instead of the whole help pushing the
// message off the screen; a size out of range says the range.
#include "run_program.hpp"

#include <algorithm>
#include <filesystem>
#include <gtest/gtest.h>
#include <set>
#include <string>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;

// Every program the build made: texgraph-* in its bin/ folder.
std::vector<std::string> programs() {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(TEXGRAPH_BIN_DIR)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("texgraph-", 0) == 0 && entry.is_regular_file()) names.insert(name);
    }
    return {names.begin(), names.end()};
}

std::size_t lines(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) +
           (text.empty() || text.back() == '\n' ? 0 : 1);
}

TEST(UsageErrors, EveryProgramExitsTwoWithOneLineForAnUnknownOption) {
    const auto names = programs();
    ASSERT_GE(names.size(), 30u) << "the programs are built";
    for (const std::string& program : names) {
        const auto result = runProgram(program, {"--no-such-option"});
        EXPECT_EQ(result.exitCode, 2) << program << ": " << result.output;
        EXPECT_EQ(lines(result.output), 1u) << program << ": " << result.output;
        // A program with a required argument says that one first (CLI11 checks it before extra options).
        EXPECT_TRUE(result.output.find("--no-such-option") != std::string::npos ||
                    result.output.find(" is required (see") != std::string::npos)
            << program << ": " << result.output;
        EXPECT_NE(result.output.find("(see " + program + " --help)"), std::string::npos)
            << program << ": " << result.output;
    }
}

TEST(UsageErrors, EveryProgramWithASizeSaysItsRange) {
    int withSize = 0;
    for (const std::string& program : programs()) {
        const auto help = runProgram(program, {"--help"});
        ASSERT_EQ(help.exitCode, 0) << program << ": " << help.output;
        if (help.output.find("  --size ") == std::string::npos) continue;
        ++withSize;
        for (const char* size : {"99999x99999", "512", "0x4"}) {
            const auto result = runProgram(program, {"--size", size});
            EXPECT_EQ(result.exitCode, 2) << program << " --size " << size << ": " << result.output;
            EXPECT_EQ(lines(result.output), 1u) << program << ": " << result.output;
            EXPECT_NE(result.output.find("--size"), std::string::npos) << program << ": " << result.output;
            if (std::string(size) != "512")
                EXPECT_NE(result.output.find(", 16384]"), std::string::npos)
                    << program << ": " << result.output;
            else
                EXPECT_NE(result.output.find("expected WxH"), std::string::npos)
                    << program << ": " << result.output;
        }
    }
    EXPECT_GE(withSize, 20) << "the samples, the benchmarks, the demo and the viewer take --size WxH";
}

TEST(UsageErrors, EnumValuesAreLowerCaseAndTheValidOnesAreListed) {
    const auto result = runProgram("texgraph-texture", {"image.png", "--wrap", "spiral"});
    EXPECT_EQ(result.exitCode, 2) << result.output;
    EXPECT_EQ(lines(result.output), 1u) << result.output;
    for (const char* valid : {"repeat", "mirrored_repeat", "clamp_to_edge", "clamp_to_border"})
        EXPECT_NE(result.output.find(valid), std::string::npos) << valid << ": " << result.output;
}

} // namespace
} // namespace texgraph::testing
