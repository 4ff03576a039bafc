#include "texview_run.hpp"

#include "run_program.hpp"
#include "texgraph/image_io.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {

void expectCleanTexviewOutput(const std::string& output, std::string_view allowedWarning) {
    for (const char* bad : {"Validation Error", "Validation Warning", "VUID-"})
        EXPECT_EQ(output.find(bad), std::string::npos) << output;
    for (std::size_t at = output.find("warning:"); at != std::string::npos;
         at = output.find("warning:", at + 1)) {
        const std::string line = output.substr(at, output.find('\n', at) - at);
        EXPECT_TRUE(!allowedWarning.empty() && line.find(allowedWarning) != std::string::npos) << output;
    }
}

Image texviewImage(const std::filesystem::path& scene, const std::filesystem::path& out,
                   const std::vector<std::string>& arguments, bool allowWarnings) {
    std::filesystem::remove(out);
    std::vector<std::string> all{scene.string(), "--out", out.string()};
    all.insert(all.end(), arguments.begin(), arguments.end());
    const auto run = runProgram("texgraph-view", all, {{"TEXGRAPH_VALIDATION", "1"}});
    EXPECT_EQ(run.exitCode, 0) << run.output;
    if (allowWarnings)
        expectCleanTexviewOutput(run.output, "warning:");
    else
        expectCleanTexviewOutput(run.output);
    return run.exitCode == 0 ? readImage(out, ColorSpace::Linear) : Image{};
}

} // namespace texgraph::testing
