// The bad-input corpus (tests/bad_inputs/, written for texgraph) and the glTF validator's malformed files
// (../shared/bad-inputs/), each given to the programs that read that kind of file as a user would: glTF to
// texgraph-bake and texgraph-view, images to texgraph-texture, technique JSON to texgraph-multitexture. Every one must end with exit 1
// and an error that names the file and what is wrong with it (the JSON path where there is one), with
// validation on and no validation message, no crash or sanitizer report, and no output written.
#include "run_program.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iostream>
#include <map>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(TEXGRAPH_SOURCE_DIR) / "tests" / "bad_inputs";

struct BadInput {
    const char* file;
    const char* expected; // part of the error
};

// What each file is, and the part of the message that says so.
const BadInput kCorpusFiles[] = {
    {"truncated.glb", "Invalid glTF binary"},
    {"wrong_chunk_length.glb", "Invalid glTF binary"},
    {"accessor_beyond_buffer.gltf", "POSITION (accessor 0): 100 elements from offset 0 need 1200 bytes"},
    {"bufferview_beyond_buffer.gltf",
     "buffer view 1 (offset 36, length 4000) reaches past the end of buffer 0"},
    {"index_beyond_vertices.gltf", "index 7 at position 2 is out of range (3 vertices)"},
    {"nan_position.gltf", "POSITION: element 0 component 1 is NaN"},
    {"inf_position.gltf", "POSITION: element 0 component 1 is infinite"},
    {"absurd_count.gltf", "2147483647 elements from offset 0 need 4294967294 bytes"},
    {"missing_buffer.gltf", "buffers[0].uri: \"nowhere.bin\": no such file"},
    {"missing_image.gltf", "images[0].uri: \"nowhere.png\": no such file"},
    {"uri_leaves_folder.gltf", "buffers[0].uri: \"../outside.bin\" leads outside the model's folder"},
    {"uri_absolute.gltf", "buffers[0].uri: \"/etc/hostname\" is an absolute path"},
    {"zero_size.png", "cannot read image"},
    {"huge_header.png", "its header claims 65536 x 65536 pixels"},
    {"corrupt.png", "cannot read image"},
    {"technique_pass_cycle.json", "passes: cycle between extra passes: a -> b -> a"},
    {"technique_unknown_function.json", "stages[0].combine.rgb.function: unknown function \"MULTIPLY_ADD\""},
    {"technique_wrong_type.json", "stages[0].combine.rgb.scale: expected an integer, got a string"},
};

std::size_t filesIn(const fs::path& folder) {
    if (!fs::exists(folder)) return 0;
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(folder), fs::directory_iterator()));
}

// What every refusal must look like: exit 1, the file and the defect named, no validation message, crash or
// sanitizer report, and nothing in the output folder.
void expectCleanRefusal(const ProgramResult& result, const fs::path& input, const fs::path& out,
                        const std::string& expected) {
    EXPECT_EQ(result.exitCode, 1) << result.output;
    EXPECT_NE(result.output.find(input.string()), std::string::npos) << "names the file:\n" << result.output;
    EXPECT_NE(result.output.find(expected), std::string::npos) << "says what is wrong:\n" << result.output;
    for (const char* bad :
         {"Validation Error", "VUID-", "AddressSanitizer", "runtime error:", "terminate called"})
        EXPECT_EQ(result.output.find(bad), std::string::npos) << result.output;
    EXPECT_EQ(filesIn(out), 0u) << "nothing written";
}

// Runs the readers of `input`'s kind with their output in the empty folder `out` (glTF goes to both texgraph-bake
// and texgraph-view); `expected` is part of the message, or per program for the glTF validator's files.
void expectRefused(const fs::path& input, const fs::path& out, const std::string& expected,
                   const std::string& texviewExpected = "") {
    SCOPED_TRACE(input.string());
    fs::create_directories(out);
    const std::string extension = input.extension().string();
    const std::map<std::string, std::string> validation{{"TEXGRAPH_VALIDATION", "1"}};
    if (extension == ".gltf" || extension == ".glb") {
        expectCleanRefusal(
            runProgram("texgraph-bake", {input.string(), "--out", out.string(), "--atlas-size", "64"}, validation),
            input, out, expected);
        expectCleanRefusal(runProgram("texgraph-view", {input.string(), "--out", (out / "view.png").string(),
                                                  "--size", "32x32", "--env-size", "8"},
                                      validation),
                           input, out, texviewExpected.empty() ? expected : texviewExpected);
    } else if (extension == ".png") {
        expectCleanRefusal(
            runProgram("texgraph-texture", {input.string(), "--out", (out / "image.png").string()}, validation),
            input, out, expected);
    } else {
        expectCleanRefusal(runProgram("texgraph-multitexture",
                                      {"--graph", input.string(), "--size", "32x32", "--out",
                                       (out / "image.png").string()},
                                      validation),
                           input, out, expected);
    }
}

TEST(BadInputs, TheCorpusIsRefusedClearly) {
    const auto dir = freshOutputDirectory("bad-inputs");
    std::size_t checked = 0;
    for (const BadInput& bad : kCorpusFiles) {
        const fs::path input = kCorpus / bad.file;
        ASSERT_TRUE(fs::exists(input)) << input;
        expectRefused(input, dir / bad.file, bad.expected);
        ++checked;
    }
    // Every file of the folder is in the table above.
    std::size_t inFolder = 0;
    for (const auto& entry : fs::directory_iterator(kCorpus))
        inFolder += entry.path().filename() != "README.md";
    EXPECT_EQ(checked, inFolder) << "a file in tests/bad_inputs/ that no case reads";
}

// A buffer whose URI is a link in the model's folder to a file outside it is refused like "../".
TEST(BadInputs, LinksOutOfTheModelsFolderAreRefused) {
    const auto dir = freshOutputDirectory("bad-inputs-link");
    const fs::path model = dir / "model", outside = dir / "outside.bin";
    fs::create_directories(model);
    fs::copy_file(kCorpus / "missing_buffer.gltf", model / "scene.gltf");
    { std::ofstream(outside, std::ios::binary) << std::string(80, '\0'); }
    fs::create_symlink(outside, model / "nowhere.bin");
    expectRefused(model / "scene.gltf", dir / "out",
                  "buffers[0].uri: \"nowhere.bin\" leads outside the model's folder");
}

TEST(BadInputs, TheGltfValidatorsMalformedFilesAreRefusedClearly) {
    const fs::path shared = fs::path(TEXGRAPH_SHARED_DIR) / "bad-inputs" / "gltf-validator";
    if (!fs::exists(shared)) GTEST_SKIP() << shared.string() << ": ../shared is absent";
    const auto dir = freshOutputDirectory("bad-inputs-validator");
    std::size_t checked = 0;
    for (const auto& entry : fs::recursive_directory_iterator(shared)) {
        const std::string extension = entry.path().extension().string();
        if (extension != ".gltf" && extension != ".glb") continue;
        // The error names the file; what is wrong differs per file, and is checked by the message's form.
        expectRefused(entry.path(), dir / std::to_string(checked), "texgraph-bake: error: ", "texgraph-view: error: ");
        ++checked;
    }
    std::cout << checked << " malformed glTF files refused\n";
    EXPECT_EQ(checked, 40u);
}

} // namespace
} // namespace texgraph::testing
