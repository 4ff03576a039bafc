#include "texview_run.hpp"

#include "run_program.hpp"
#include "texgraph/image_io.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {

Image texviewImage(const std::filesystem::path& scene, const std::filesystem::path& out,
                   const std::vector<std::string>& arguments, bool allowWarnings) {
    std::filesystem::remove(out);
    std::vector<std::string> all{scene.string(), "--out", out.string()};
    all.insert(all.end(), arguments.begin(), arguments.end());
    const auto run = runProgram("texgraph-view", all, {{"TEXGRAPH_VALIDATION", "1"}});
    EXPECT_EQ(run.exitCode, 0) << run.output;
    for (const char* bad : {"Validation Error", "Validation Warning", "VUID-"})
        EXPECT_EQ(run.output.find(bad), std::string::npos) << run.output;
    if (!allowWarnings) EXPECT_EQ(run.output.find("warning:"), std::string::npos) << run.output;
    return run.exitCode == 0 ? readImage(out, ColorSpace::Linear) : Image{};
}

} // namespace texgraph::testing
