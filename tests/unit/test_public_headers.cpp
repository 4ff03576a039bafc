// The two umbrella headers include every public header, as docs/library.md promises, so that a new header cannot
// be left out (the installed-package test then compiles them all through gpu/all.hpp): texgraph/texgraph.hpp
// every Vulkan-free one, texgraph/gpu/all.hpp that and every Vulkan-typed one.
//
// This file also includes texgraph/texgraph.hpp, and the unit tests compile where any Vulkan header is an
// #error (tests/CMakeLists.txt): a Vulkan-free header that reached Vulkan would fail this build.
#include "shaders/read_file.hpp"
#include "texgraph/texgraph.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <string>

namespace {

// A header that cannot be read throws (bad_optional_access), failing the test.
std::string readFile(const std::filesystem::path& file) {
    return texgraph::shader::readWholeFile(file).value();
}

// Counts the headers of `folder` (other than `umbrella`) and expects `umbrella` to include each as
// "prefix/name".
int expectUmbrellaIncludesFolder(const std::filesystem::path& umbrella, const std::filesystem::path& folder,
                                 const std::string& prefix) {
    const std::string text = readFile(umbrella);
    int headers = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (entry.path().extension() != ".hpp" || entry.path() == umbrella) continue;
        ++headers;
        EXPECT_NE(text.find("#include \"" + prefix + "/" + name + "\""), std::string::npos)
            << umbrella.filename() << " leaves out " << prefix << "/" << name;
    }
    return headers;
}

const std::filesystem::path kInclude = std::filesystem::path(TEXGRAPH_SOURCE_DIR) / "engine" / "include";

TEST(PublicHeaders, TheVulkanFreeUmbrellaIncludesEveryVulkanFreeHeader) {
    EXPECT_GE(expectUmbrellaIncludesFolder(kInclude / "texgraph" / "texgraph.hpp", kInclude / "texgraph",
                                           "texgraph"),
              40);
}

TEST(PublicHeaders, TheGpuUmbrellaIncludesTheOtherAndEveryGpuHeader) {
    const auto umbrella = kInclude / "texgraph" / "gpu" / "all.hpp";
    EXPECT_NE(readFile(umbrella).find("#include \"texgraph/texgraph.hpp\""), std::string::npos);
    EXPECT_GE(expectUmbrellaIncludesFolder(umbrella, kInclude / "texgraph" / "gpu", "texgraph/gpu"), 20);
}

// No Vulkan-free header names a Vulkan-typed one: the Vulkan-free API stays usable without a Vulkan SDK.
TEST(PublicHeaders, VulkanFreeHeadersIncludeNoGpuHeader) {
    for (const auto& entry : std::filesystem::directory_iterator(kInclude / "texgraph")) {
        if (entry.path().extension() != ".hpp") continue;
        const std::string text = readFile(entry.path());
        EXPECT_EQ(text.find("#include \"texgraph/gpu/"), std::string::npos) << entry.path().filename();
        EXPECT_EQ(text.find("#include <vulkan/"), std::string::npos) << entry.path().filename();
    }
}

} // namespace
