// The on-disk SPIR-V cache behind ShaderCompiler: hits, misses when anything that goes into the SPIR-V
// changes, --no-cache, and recovery from corrupt entries. No Vulkan device is needed.
#include "texgraph/shader_compiler.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <random>
#include <string>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;
using texgraph::ShaderCompiler;
using texgraph::ShaderRequest;
using texgraph::ShaderStage;

namespace {

constexpr std::uint32_t spirvMagic = 0x07230203;

constexpr const char* litShader = R"(#version 460
#include "inc/tint.glsl"
layout(location = 0) out vec4 outColor;
void main() {
    outColor = tint(vec4(BRIGHTNESS));
}
)";

std::string tintHeader(const std::string& factor) {
    return "#ifndef TINT_GLSL\n#define TINT_GLSL\nvec4 tint(vec4 c) { return c * " + factor + "; }\n#endif\n";
}

fs::path uniqueTemporaryDirectory() {
    const std::string testName = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::random_device entropy;
    for (;;) {
        const fs::path candidate =
            fs::temp_directory_path() / ("texgraph-cache-test-" + testName + "-" + std::to_string(entropy()));
        if (fs::create_directory(candidate)) return candidate;
    }
}

void writeFile(const fs::path& path, const std::string& bytes) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

std::string readFile(const fs::path& path) {
    std::ifstream stream(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

std::string bytesOf(const std::vector<std::uint32_t>& words) {
    return {reinterpret_cast<const char*>(words.data()), words.size() * sizeof(std::uint32_t)};
}

std::vector<fs::path> filesIn(const fs::path& directory) {
    std::vector<fs::path> files;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(directory, error))
        files.push_back(entry.path());
    return files;
}

// Each test gets its own shader directory (holding lit.frag and its header) and cache directory.
class ShaderCacheTest : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = uniqueTemporaryDirectory();
        writeFile(shaderDir() / "lit.frag", litShader);
        writeFile(shaderDir() / "inc" / "tint.glsl", tintHeader("0.5"));
    }
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(root_, ignored);
    }

    fs::path shaderDir() const { return root_ / "shaders"; }
    fs::path cacheDir() const { return root_ / "cache"; }
    fs::path cacheFileOf(const texgraph::CompiledShader& compiled) const {
        return cacheDir() / (compiled.cacheKey + ".spv");
    }
    ShaderCompiler makeCompiler(bool useCache = true) const {
        return ShaderCompiler({.shaderDir = shaderDir(), .cacheDir = cacheDir(), .useCache = useCache});
    }

    const ShaderRequest litRequest{"lit.frag", ShaderStage::Fragment, {{"BRIGHTNESS", "1.0"}}};

private:
    fs::path root_;
};

TEST_F(ShaderCacheTest, SecondCompileHitsAndGivesIdenticalSpirv) {
    ShaderCompiler compiler = makeCompiler();
    const auto first = compiler.compile(litRequest);
    EXPECT_FALSE(first.fromCache);
    EXPECT_EQ(compiler.stats().misses, 1);
    EXPECT_EQ(compiler.stats().hits, 0);
    EXPECT_EQ(readFile(cacheFileOf(first)), bytesOf(first.spirv));

    const auto second = compiler.compile(litRequest);
    EXPECT_TRUE(second.fromCache);
    EXPECT_EQ(compiler.stats().hits, 1);
    EXPECT_EQ(compiler.stats().misses, 1);
    EXPECT_EQ(second.cacheKey, first.cacheKey);
    EXPECT_EQ(second.spirv, first.spirv);
}

TEST_F(ShaderCacheTest, AnotherCompilerReusesTheDiskCache) {
    const auto first = makeCompiler().compile(litRequest);
    ShaderCompiler later = makeCompiler();
    const auto second = later.compile(litRequest);
    EXPECT_TRUE(second.fromCache);
    EXPECT_EQ(later.stats().hits, 1);
    EXPECT_EQ(later.stats().misses, 0);
    EXPECT_EQ(second.spirv, first.spirv);
}

TEST_F(ShaderCacheTest, LeavesOnlyTheEntryInTheCacheDirectory) {
    // The atomic write goes through a temporary file, which must not be left behind.
    const auto compiled = makeCompiler().compile(litRequest);
    EXPECT_EQ(filesIn(cacheDir()), std::vector<fs::path>{cacheFileOf(compiled)});
}

TEST_F(ShaderCacheTest, ChangingAnIncludedFileMisses) {
    ShaderCompiler compiler = makeCompiler();
    const auto before = compiler.compile(litRequest);
    writeFile(shaderDir() / "inc" / "tint.glsl", tintHeader("0.25"));

    const auto after = compiler.compile(litRequest);
    EXPECT_FALSE(after.fromCache);
    EXPECT_EQ(compiler.stats().misses, 2);
    EXPECT_EQ(compiler.stats().hits, 0);
    EXPECT_NE(after.cacheKey, before.cacheKey);
    EXPECT_NE(after.spirv, before.spirv);
}

// The key follows #include lines as written. A file that is reached some other way (here: behind a comment
// on the include's line, which glslang's preprocessor skips) is outside the key, so the result is not kept:
// editing that file later must not bring back the old SPIR-V.
TEST_F(ShaderCacheTest, AnIncludeTheKeyCannotSeeIsNeverCached) {
    std::string hidden = litShader;
    hidden.replace(hidden.find("#include"), 0, "/* tint */ ");
    writeFile(shaderDir() / "hidden.frag", hidden);
    const ShaderRequest request{"hidden.frag", ShaderStage::Fragment, {{"BRIGHTNESS", "1.0"}}};
    ShaderCompiler compiler = makeCompiler();
    const auto first = compiler.compile(request);
    EXPECT_FALSE(fs::exists(cacheFileOf(first))) << "stored under a key blind to inc/tint.glsl";
    writeFile(shaderDir() / "inc" / "tint.glsl", tintHeader("0.25"));
    const auto second = compiler.compile(request);
    EXPECT_FALSE(second.fromCache);
    EXPECT_NE(second.spirv, first.spirv);
}

TEST_F(ShaderCacheTest, ChangingADefineMisses) {
    ShaderCompiler compiler = makeCompiler();
    const auto bright = compiler.compile(litRequest);
    const auto dim = compiler.compile({"lit.frag", ShaderStage::Fragment, {{"BRIGHTNESS", "0.1"}}});
    EXPECT_FALSE(dim.fromCache);
    EXPECT_NE(dim.cacheKey, bright.cacheKey);
    EXPECT_EQ(compiler.stats().misses, 2);
    // And the first variant is still there.
    EXPECT_TRUE(compiler.compile(litRequest).fromCache);
}

TEST_F(ShaderCacheTest, DisabledCacheNeverTouchesTheDisk) {
    ShaderCompiler compiler = makeCompiler(false);
    EXPECT_TRUE(compiler.cacheDirectory().empty());
    const auto first = compiler.compile(litRequest);
    const auto second = compiler.compile(litRequest);
    EXPECT_FALSE(first.fromCache);
    EXPECT_FALSE(second.fromCache);
    EXPECT_EQ(second.spirv, first.spirv);
    EXPECT_EQ(compiler.stats().hits, 0);
    EXPECT_FALSE(fs::exists(cacheDir()));
}

TEST_F(ShaderCacheTest, DisabledCacheIgnoresExistingEntries) {
    const auto cached = makeCompiler().compile(litRequest);
    writeFile(cacheFileOf(cached), "not spir-v");
    ShaderCompiler compiler = makeCompiler(false);
    const auto compiled = compiler.compile(litRequest);
    EXPECT_FALSE(compiled.fromCache);
    EXPECT_EQ(compiled.spirv, cached.spirv);
    EXPECT_EQ(readFile(cacheFileOf(cached)), "not spir-v");
}

TEST_F(ShaderCacheTest, CorruptEntryIsRecompiledAndReplaced) {
    const auto good = makeCompiler().compile(litRequest);
    std::string wrongMagic = bytesOf(good.spirv);
    wrongMagic[0] = static_cast<char>(wrongMagic[0] ^ 0x5a);
    const std::string notWholeWords = bytesOf(good.spirv).substr(0, 4 * 7 + 2);
    const std::vector<std::string> corruptions{"", "garbage", wrongMagic, notWholeWords,
                                               bytesOf({spirvMagic})};

    for (const std::string& corrupt : corruptions) {
        writeFile(cacheFileOf(good), corrupt);
        ShaderCompiler compiler = makeCompiler();
        const auto compiled = compiler.compile(litRequest);
        EXPECT_FALSE(compiled.fromCache) << corrupt.size() << " bytes";
        EXPECT_EQ(compiler.stats().misses, 1);
        EXPECT_EQ(compiled.spirv, good.spirv);
        EXPECT_EQ(readFile(cacheFileOf(good)), bytesOf(good.spirv)) << "the corrupt entry was not replaced";
    }
}

} // namespace
