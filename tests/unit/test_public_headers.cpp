// texgraph/texgraph.hpp includes every public header, as the README promises, so that a new header cannot be
// left out of it (the installed-package test then compiles them all through it).
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace {

TEST(PublicHeaders, TheUmbrellaHeaderIncludesEveryOne) {
    const std::filesystem::path folder =
        std::filesystem::path(TEXGRAPH_SOURCE_DIR) / "engine" / "include" / "texgraph";
    std::ifstream in(folder / "texgraph.hpp");
    std::stringstream text;
    text << in.rdbuf();
    int headers = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (entry.path().extension() != ".hpp" || name == "texgraph.hpp") continue;
        ++headers;
        EXPECT_NE(text.str().find("#include \"texgraph/" + name + "\""), std::string::npos) << name;
    }
    EXPECT_GT(headers, 50);
}

} // namespace
