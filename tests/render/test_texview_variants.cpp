// KHR_materials_variants through texgraph-view: a quad whose file material is grey and whose variants
// "red" and "blue" read solid textures of those colours. Each variant shows its colour (the base-colour
// debug view is the texel), decodes only its own image, is found by name or index, and an unknown one is an
// error naming the file's variants; --explain lists the extension and the variants.
#include "quad_scene.hpp"
#include "run_program.hpp"
#include "texgraph/image_io.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Shown {
    ProgramResult run;
    glm::vec3 centre{-1.0f};
};

Shown show(const fs::path& file, const std::vector<std::string>& extra) {
    const fs::path out = file.parent_path() / "view.exr";
    fs::remove(out);
    std::vector<std::string> arguments{file.string(), "--out",        out.string(), "--size",
                                       "32x32",       "--debug-view", "base-color", "--explain"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    Shown shown;
    shown.run = runProgram("texgraph-view", arguments, {{"TEXGRAPH_VALIDATION", "1"}});
    for (const char* bad : {"Validation Error", "Validation Warning", "VUID-", "warning:"})
        EXPECT_EQ(shown.run.output.find(bad), std::string::npos) << shown.run.output;
    if (shown.run.exitCode == 0) {
        const Image image = readImage(out, ColorSpace::Linear);
        shown.centre = glm::vec3(image.at(16, 16, 0), image.at(16, 16, 1), image.at(16, 16, 2));
    }
    return shown;
}

void expectColour(const Shown& shown, glm::vec3 expected, const char* what) {
    ASSERT_EQ(shown.run.exitCode, 0) << shown.run.output;
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(shown.centre[c], expected[c], 1e-3) << what << ", channel " << c;
}

TEST(TexviewVariants, EachVariantShowsItsMaterialAndDecodesOnlyItsImages) {
    const auto dir = freshOutputDirectory("texview-variants");
    const fs::path file = writeVariantQuadScene(dir);
    const Shown own = show(file, {});
    expectColour(own, glm::vec3(0.5f), "the file's material");
    EXPECT_NE(own.run.output.find("0 images of 2 decoded"), std::string::npos) << own.run.output;
    EXPECT_NE(own.run.output.find("extension KHR_materials_variants: --variant NAME"), std::string::npos)
        << own.run.output;
    EXPECT_NE(own.run.output.find("material variant 1 \"blue\"\n"), std::string::npos) << own.run.output;

    const Shown red = show(file, {"--variant", "red"});
    expectColour(red, {1, 0, 0}, "variant red");
    EXPECT_NE(red.run.output.find("material variant 0 \"red\": drawn"), std::string::npos) << red.run.output;
    EXPECT_NE(red.run.output.find("1 image of 2 decoded"), std::string::npos) << red.run.output;
    EXPECT_NE(red.run.output.find("red.png): decoded once"), std::string::npos) << red.run.output;

    expectColour(show(file, {"--variant", "1"}), {0, 0, 1}, "variant 1 by index");

    const Shown unknown = show(file, {"--variant", "green"});
    EXPECT_EQ(unknown.run.exitCode, 1);
    EXPECT_NE(unknown.run.output.find("has no material variant \"green\" (variants: 0 \"red\", 1 \"blue\")"),
              std::string::npos)
        << unknown.run.output;
}

TEST(TexviewVariants, AMappingToAVariantTheFileLacksIsRefused) {
    const auto dir = freshOutputDirectory("texview-variants-bad");
    const fs::path file = writeVariantQuadScene(dir);
    std::ifstream in(file);
    json d = json::parse(in);
    in.close();
    d["meshes"][0]["primitives"][0]["extensions"]["KHR_materials_variants"]["mappings"][1]["variants"] = {7};
    std::ofstream(file) << d.dump();
    const Shown shown = show(file, {});
    EXPECT_EQ(shown.run.exitCode, 1);
    EXPECT_NE(shown.run.output.find("meshes[0].primitives[0].extensions.KHR_materials_variants.mappings[1]."
                                    "variants[0]: variant 7 does not exist (the file names 2)"),
              std::string::npos)
        << shown.run.output;
}

} // namespace
} // namespace texgraph::testing
