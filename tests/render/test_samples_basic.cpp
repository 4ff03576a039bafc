// The technique samples (texgraph-texenv, texgraph-combine, texgraph-wrap, texgraph-abcd, texgraph-alphatest,
// texgraph-bump) as a user runs them: each writes a non-blank image with validation on and clean, follows the
// exit-code conventions (0, 2 for usage errors), and prints what it promises (the undefined texenv cells; A*B
// + C*D's multipass-vs-multitexture difference; the alpha sample's order difference).
#include "run_program.hpp"
#include "texgraph/image_io.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <regex>
#include <set>

namespace texgraph::testing {
namespace {

std::filesystem::path freshDirectory() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("samples-basic-") + info->test_suite_name() + "-" + info->name();
    for (char& c : name)
        if (c == '/') c = '-';
    const auto dir = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// Runs a sample with validation on; any validation message in its output fails the test.
ProgramResult runSample(const std::string& sample, const std::vector<std::string>& arguments) {
    auto result = runProgram(sample, arguments, {{"TEXGRAPH_VALIDATION", "1"}});
    EXPECT_EQ(result.output.find("validation error"), std::string::npos) << result.output;
    EXPECT_EQ(result.output.find("validation warning"), std::string::npos) << result.output;
    return result;
}

std::size_t distinctValues(const Image& image, int channel) {
    std::set<float> values;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            values.insert(image.at(x, y, channel));
    return values.size();
}

// The "max difference ...: N/255" that texgraph-abcd prints; -1 when absent.
int printedMaxDifference(const std::string& output) {
    std::smatch match;
    static const std::regex pattern("max difference multipass vs multitexture: ([0-9]+)/255");
    return std::regex_search(output, match, pattern) ? std::stoi(match[1].str()) : -1;
}

class SampleBasicEach : public ::testing::TestWithParam<std::string> {};

TEST_P(SampleBasicEach, WritesAVariedImage) {
    const auto out = freshDirectory() / (GetParam() + ".png");
    const auto result = runSample(GetParam(), {"--out", out.string(), "--size", "240x200"});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    ASSERT_TRUE(std::filesystem::exists(out)) << result.output;
    const Image image = readImage(out, ColorSpace::Srgb);
    EXPECT_EQ(image.width, 240);
    EXPECT_EQ(image.height, 200);
    EXPECT_GT(distinctValues(image, 0), 16u) << out << " looks blank";
}

TEST_P(SampleBasicEach, HelpExitsZero) {
    const auto result = runSample(GetParam(), {"--help"});
    EXPECT_EQ(result.exitCode, 0) << result.output;
    EXPECT_NE(result.output.find("Usage"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("--intermediate"), std::string::npos) << result.output;
}

TEST_P(SampleBasicEach, UnknownFlagExitsTwo) {
    const auto result = runSample(GetParam(), {"--no-such-flag"});
    EXPECT_EQ(result.exitCode, 2) << result.output;
    EXPECT_NE(result.output.find("--no-such-flag"), std::string::npos) << result.output;
}

TEST_P(SampleBasicEach, BogusFormExitsTwo) {
    const auto out = freshDirectory() / "x.png";
    const auto result = runSample(GetParam(), {"--form", "bogus", "--out", out.string()});
    EXPECT_EQ(result.exitCode, 2) << result.output;
    EXPECT_NE(result.output.find("bogus"), std::string::npos) << result.output;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_P(SampleBasicEach, ZeroSizeExitsTwo) {
    const auto out = freshDirectory() / "x.png";
    const auto result = runSample(GetParam(), {"--size", "0x5", "--out", out.string()});
    EXPECT_EQ(result.exitCode, 2) << result.output;
    EXPECT_NE(result.output.find("0x5"), std::string::npos) << result.output;
    EXPECT_FALSE(std::filesystem::exists(out));
}

INSTANTIATE_TEST_SUITE_P(SampleBasic, SampleBasicEach,
                         ::testing::Values("texgraph-texenv", "texgraph-combine", "texgraph-wrap",
                                           "texgraph-abcd", "texgraph-alphatest", "texgraph-bump",
                                           "texgraph-displacement"),
                         // Named by the program's folder: a test name cannot hold the hyphen.
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             return info.param.substr(std::string("texgraph-").size());
                         });

// Each tile says what it shows: along its bottom a dark band with light text (the wrap sample's 2 x 2 tiles,
// each a wrap mode's name, written from the band's left end).
TEST(SampleBasic, TilesCarryTheirCaption) {
    const auto out = freshDirectory() / "wrap.png";
    const auto result = runSample("texgraph-wrap", {"--out", out.string(), "--size", "256x256"});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    const Image image = readImage(out, ColorSpace::Srgb);
    for (int tile = 0; tile < 4; ++tile) {
        const int x0 = (tile % 2) * 128, y1 = (tile / 2 + 1) * 128;
        int text = 0, dark = 0, band = 0;
        for (int y = y1 - 12; y < y1; ++y)
            for (int x = x0; x < x0 + 64; ++x) {
                const float value = (image.at(x, y, 0) + image.at(x, y, 1) + image.at(x, y, 2)) / 3.0f;
                text += value > 0.8f;
                dark += value < 0.4f;
                ++band;
            }
        EXPECT_GT(text, 20) << "tile " << tile << ": no caption text";
        EXPECT_GT(dark, band / 2) << "tile " << tile << ": no dark band under the text";
    }
}

TEST(SampleBasic, TexenvNamesTheFourUndefinedCells) {
    const auto out = freshDirectory() / "texenv.png";
    const auto result = runSample("texgraph-texenv", {"--out", out.string(), "--size", "240x200"});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    // OpenGL defines DECAL for RGB and RGBA textures only.
    for (const char* undefined :
         {"DECAL x ALPHA:", "DECAL x LUMINANCE:", "DECAL x LUMINANCE_ALPHA:", "DECAL x INTENSITY:"})
        EXPECT_NE(result.output.find(std::string("marked, not drawn: ") + undefined), std::string::npos)
            << undefined << " is undefined: " << result.output;
    EXPECT_NE(result.output.find("4 undefined"), std::string::npos) << result.output;
    for (const char* other : {"DECAL x RGB:", "DECAL x RGBA:", "BLEND x ALPHA:", "REPLACE x INTENSITY:"})
        EXPECT_EQ(result.output.find(std::string("marked, not drawn: ") + other), std::string::npos)
            << other << " is defined: " << result.output;
    EXPECT_NE(result.output.find("REPLACE MODULATE DECAL BLEND ADD"), std::string::npos) << "the row legend";
    EXPECT_NE(result.output.find("ALPHA LUMINANCE LUMINANCE_ALPHA INTENSITY RGB RGBA"), std::string::npos)
        << "the column legend";
}

TEST(SampleBasic, AbcdMultipassMatchesMultitextureAtRgba32f) {
    const auto dir = freshDirectory();
    // --form is ignored: both forms are always rendered.
    const auto result = runSample("texgraph-abcd", {"--out", (dir / "abcd.png").string(), "--size", "240x200",
                                                    "--intermediate", "rgba32f", "--form", "multitexture"});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    const int difference = printedMaxDifference(result.output);
    ASSERT_GE(difference, 0) << "no max difference printed: " << result.output;
    EXPECT_LE(difference, 1) << result.output;
    EXPECT_NE(result.output.find("plan \"extra_pass_ab_plus_cd\": multipass"), std::string::npos)
        << result.output;
    EXPECT_NE(result.output.find("plan \"extra_pass_ab_plus_cd\": multitexture"), std::string::npos)
        << result.output;
    EXPECT_NE(result.output.find("-> pass:cd"), std::string::npos)
        << "the extra pass's target: " << result.output;
    EXPECT_NE(result.output.find("why:"), std::string::npos) << result.output;
}

TEST(SampleBasic, AbcdPrintsTheDifferenceAtRgba8) {
    const auto dir = freshDirectory();
    const auto result = runSample("texgraph-abcd", {"--out", (dir / "abcd.png").string(), "--size", "240x200",
                                                    "--intermediate", "rgba8"});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    EXPECT_GE(printedMaxDifference(result.output), 0) << "no max difference printed: " << result.output;
    EXPECT_NE(result.output.find("intermediate rgba8"), std::string::npos) << result.output;
}

// "shuffled vs sorted: max difference N/255 over M pixels", as texgraph-alphatest prints it; {-1, -1} when
// absent.
std::pair<int, int> printedOrderDifference(const std::string& output) {
    std::smatch match;
    static const std::regex pattern("shuffled vs sorted: max difference ([0-9]+)/255 over ([0-9]+) pixels");
    if (!std::regex_search(output, match, pattern)) return {-1, -1};
    return {std::stoi(match[1].str()), std::stoi(match[2].str())};
}

// The lecture's "what about the order?" as the sample answers it: the alpha test and alpha-to-coverage give
// the same image in both draw orders, blending does not; and the coverage per mip level it prints.
TEST(SampleBasic, AlphatestOrderMattersOnlyForBlending) {
    const auto dir = freshDirectory();
    for (const auto& [mode, form] : {std::pair{"test", "multipass"}, std::pair{"coverage", "multitexture"},
                                     std::pair{"blend", "multitexture"}}) {
        const auto result = runSample("texgraph-alphatest",
                                      {"--out", (dir / (std::string(mode) + ".png")).string(), "--size",
                                       "384x128", "--mode", mode, "--form", form, "--mips", "coverage"});
        ASSERT_EQ(result.exitCode, 0) << result.output;
        const auto [largest, pixels] = printedOrderDifference(result.output);
        ASSERT_GE(largest, 0) << "no order difference printed: " << result.output;
        if (std::string(mode) == "blend") {
            EXPECT_GT(largest, 32) << result.output;
            EXPECT_GT(pixels, 100) << result.output;
        } else {
            EXPECT_EQ(largest, 0) << mode << ": " << result.output;
            EXPECT_EQ(pixels, 0) << mode << ": " << result.output;
        }
        EXPECT_NE(result.output.find("coverage per mip level"), std::string::npos) << result.output;
        if (std::string(mode) == "coverage")
            EXPECT_NE(result.output.find("coverage: alpha to coverage"), std::string::npos) << result.output;
    }
    const auto bad = runSample("texgraph-alphatest", {"--mode", "sorted", "--out", (dir / "x.png").string()});
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

} // namespace
} // namespace texgraph::testing
