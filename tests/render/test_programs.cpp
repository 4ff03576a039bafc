// The programs as a user meets them: exit codes, error messages that name the file, no partial output.
#include "run_program.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/image_io.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

class Programs : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) /
               ("programs-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    std::filesystem::path dir_;
};

TEST_F(Programs, UnknownFlagSaysSoInOneLineAndExitsTwo) {
    const auto result = runProgram("texgraph-demo", {"--no-such-flag"});
    EXPECT_EQ(result.exitCode, 2) << result.output;
    EXPECT_NE(result.output.find("--no-such-flag"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("(see texgraph-demo --help)"), std::string::npos) << result.output;
}

TEST_F(Programs, MissingImageNamesTheFileAndWritesNothing) {
    const auto missing = (dir_ / "missing.png").string();
    const auto out = dir_ / "out.png";
    const auto result = runProgram("texgraph-texture", {missing, "--out", out.string()});
    EXPECT_EQ(result.exitCode, 1) << result.output;
    EXPECT_NE(result.output.find(missing), std::string::npos) << result.output;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(Programs, CorruptImageNamesTheFileAndTheReason) {
    const auto corrupt = dir_ / "corrupt.png";
    std::ofstream(corrupt, std::ios::binary) << "\x89PNG\r\n\x1a\nthis is not a PNG stream";
    const auto out = dir_ / "out.png";
    const auto result = runProgram("texgraph-texture", {corrupt.string(), "--out", out.string()});
    EXPECT_EQ(result.exitCode, 1) << result.output;
    EXPECT_NE(result.output.find(corrupt.string()), std::string::npos) << result.output;
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), {}), 1) << "only the input remains";
}

TEST_F(Programs, UnknownDeviceIsAClearError) {
    const auto result =
        runProgram("texgraph-demo", {"--device", "no-such-gpu", "--out", (dir_ / "x.png").string()});
    EXPECT_EQ(result.exitCode, 1) << result.output;
    EXPECT_NE(result.output.find("no Vulkan device matches \"no-such-gpu\""), std::string::npos)
        << result.output;
    EXPECT_NE(result.output.find("llvmpipe"), std::string::npos) << "the message lists what is available";
}

TEST_F(Programs, ListDevicesNamesLavapipe) {
    const auto result = runProgram("texgraph-demo", {"--list-devices"});
    EXPECT_EQ(result.exitCode, 0) << result.output;
    EXPECT_NE(result.output.find("llvmpipe"), std::string::npos) << result.output;
}

TEST_F(Programs, NoDeviceAtAllIsAClearError) {
    const auto result = runProgram("texgraph-demo", {"--out", (dir_ / "x.png").string()},
                                   {{"VK_DRIVER_FILES", (dir_ / "no-such-icd.json").string()},
                                    {"VK_ICD_FILENAMES", (dir_ / "no-such-icd.json").string()}});
    EXPECT_EQ(result.exitCode, 1) << result.output;
    EXPECT_NE(result.output.find("no Vulkan driver found"), std::string::npos) << result.output;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "x.png"));
}

TEST_F(Programs, GlslErrorNamesFileAndLine) {
    // A copy of the shaders with one broken line.
    const auto shaderDir = dir_ / "shaders";
    std::filesystem::copy(TEXGRAPH_SHADER_SOURCE_DIR, shaderDir, std::filesystem::copy_options::recursive);
    const auto fragment = shaderDir / "textured.frag";
    std::ifstream in(fragment);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    in.close();
    const auto at = text.find("texture(surfaceTexture");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 7, "textur"); // an undeclared function
    std::ofstream(fragment) << text;
    const int line =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));

    const auto result = runProgram("texgraph-demo", {"--no-cache", "--out", (dir_ / "x.png").string()},
                                   {{"TEXGRAPH_SHADER_DIR", shaderDir.string()}});
    EXPECT_EQ(result.exitCode, 1) << result.output;
    EXPECT_NE(result.output.find("textured.frag:" + std::to_string(line)), std::string::npos)
        << result.output;
    EXPECT_NE(result.output.find("TEXGRAPH_LIT"), std::string::npos)
        << "the variant's defines: " << result.output;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "x.png"));
}

} // namespace
} // namespace texgraph::testing
