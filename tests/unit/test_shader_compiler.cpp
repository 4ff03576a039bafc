// Run-time GLSL compilation: SPIR-V output, defines, #include resolution, error messages, stage names, the
// default directories, and every shader the engine ships. No Vulkan device is needed.
#include "texgraph/error.hpp"
#include "texgraph/shader_compiler.hpp"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <optional>
#include <random>
#include <string>
#include <system_error>

namespace fs = std::filesystem;
using texgraph::ShaderCompiler;
using texgraph::ShaderRequest;
using texgraph::ShaderStage;

namespace {

constexpr std::uint32_t spirvMagic = 0x07230203;

constexpr const char* vertexShader = R"(#version 460
layout(location = 0) in vec3 inPosition;
void main() {
    gl_Position = vec4(inPosition, 1.0);
}
)";

constexpr const char* fragmentShader = R"(#version 460
layout(location = 0) out vec4 outColor;
#ifndef TINT
#define TINT 1.0
#endif
void main() {
    outColor = vec4(TINT);
}
)";

// A new, empty directory under the system's temporary directory; its name includes the test's name so that a
// leftover one can be traced back.
fs::path uniqueTemporaryDirectory() {
    const std::string testName = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::random_device entropy;
    for (;;) {
        const fs::path candidate = fs::temp_directory_path() /
                                   ("texgraph-shader-test-" + testName + "-" + std::to_string(entropy()));
        if (fs::create_directory(candidate)) return candidate;
    }
}

void writeFile(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

// Sets (or, with nullopt, unsets) an environment variable for one test and restores it afterwards.
class ScopedEnvironmentVariable {
public:
    ScopedEnvironmentVariable(const char* name, const std::optional<std::string>& value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        apply(value);
    }
    ~ScopedEnvironmentVariable() { apply(old_); }
    ScopedEnvironmentVariable(const ScopedEnvironmentVariable&) = delete;
    ScopedEnvironmentVariable& operator=(const ScopedEnvironmentVariable&) = delete;

private:
    void apply(const std::optional<std::string>& value) const {
        if (value)
            ::setenv(name_, value->c_str(), 1);
        else
            ::unsetenv(name_);
    }
    const char* name_;
    std::optional<std::string> old_;
};

// Each test gets its own shader directory and cache directory, removed afterwards.
class ShaderCompilerTest : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = uniqueTemporaryDirectory();
        fs::create_directories(shaderDir());
    }
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(root_, ignored);
    }

    fs::path shaderDir() const { return root_ / "shaders"; }
    fs::path cacheDir() const { return root_ / "cache"; }
    void writeShader(const std::string& name, const std::string& text) const {
        writeFile(shaderDir() / name, text);
    }
    ShaderCompiler makeCompiler() const {
        return ShaderCompiler({.shaderDir = shaderDir(), .cacheDir = cacheDir()});
    }

    // The message of the texgraph::Error that compiling `request` throws, or "" after failing the test.
    std::string compileErrorOf(const ShaderRequest& request) const {
        ShaderCompiler compiler = makeCompiler();
        try {
            compiler.compile(request);
        } catch (const texgraph::Error& error) {
            return error.what();
        }
        ADD_FAILURE() << request.file << " compiled but should have failed";
        return "";
    }

private:
    fs::path root_;
};

TEST_F(ShaderCompilerTest, CompilesVertexAndFragmentShadersToSpirv) {
    writeShader("mesh.vert", vertexShader);
    writeShader("mesh.frag", fragmentShader);
    ShaderCompiler compiler = makeCompiler();

    for (const ShaderRequest& request : {ShaderRequest{"mesh.vert", ShaderStage::Vertex, {}},
                                         ShaderRequest{"mesh.frag", ShaderStage::Fragment, {}}}) {
        const texgraph::CompiledShader compiled = compiler.compile(request);
        ASSERT_GE(compiled.spirv.size(), 5u) << request.file;
        EXPECT_EQ(compiled.spirv.front(), spirvMagic) << request.file;
        EXPECT_FALSE(compiled.fromCache) << request.file;
        EXPECT_EQ(compiled.cacheKey.size(), 32u) << request.file;
        EXPECT_EQ(compiled.cacheKey.find_first_not_of("0123456789abcdef"), std::string::npos) << request.file;
    }
    EXPECT_EQ(compiler.stats().misses, 2);
    EXPECT_EQ(compiler.shaderDirectory(), shaderDir());
    EXPECT_EQ(compiler.cacheDirectory(), cacheDir());
}

TEST_F(ShaderCompilerTest, DefinesChangeTheSpirvAndTheKey) {
    writeShader("tint.frag", fragmentShader);
    ShaderCompiler compiler = makeCompiler();

    const auto plain = compiler.compile({"tint.frag", ShaderStage::Fragment, {}});
    const auto half = compiler.compile({"tint.frag", ShaderStage::Fragment, {{"TINT", "0.5"}}});
    const auto quarter = compiler.compile({"tint.frag", ShaderStage::Fragment, {{"TINT", "0.25"}}});

    EXPECT_NE(plain.cacheKey, half.cacheKey);
    EXPECT_NE(half.cacheKey, quarter.cacheKey);
    EXPECT_NE(plain.spirv, half.spirv);
    EXPECT_NE(half.spirv, quarter.spirv);
}

TEST_F(ShaderCompilerTest, TheStageIsPartOfTheKey) {
    // Valid as both stages: no inputs or outputs.
    writeShader("empty.glsl", "#version 460\nvoid main() {}\n");
    ShaderCompiler compiler = makeCompiler();
    const auto vertex = compiler.compile({"empty.glsl", ShaderStage::Vertex, {}});
    const auto fragment = compiler.compile({"empty.glsl", ShaderStage::Fragment, {}});
    EXPECT_NE(vertex.cacheKey, fragment.cacheKey);
    EXPECT_NE(vertex.spirv, fragment.spirv);
}

TEST_F(ShaderCompilerTest, ResolvesIncludesRelativeToTheIncludingFileAndTheShaderDirectory) {
    writeShader("inc/colors.glsl", R"(#ifndef COLORS_GLSL
#define COLORS_GLSL
#include "scale.glsl"
vec4 red() { return vec4(scale(1.0), 0.0, 0.0, 1.0); }
#endif
)");
    writeShader("inc/scale.glsl", R"(#ifndef SCALE_GLSL
#define SCALE_GLSL
float scale(float x) { return x * 0.5; }
#endif
)");
    // Included twice, relatively and from the shader directory: the include guards must keep one copy.
    writeShader("passes/red.frag", R"(#version 460
#include "../inc/colors.glsl"
#include <inc/colors.glsl>
layout(location = 0) out vec4 outColor;
void main() { outColor = red(); }
)");
    ShaderCompiler compiler = makeCompiler();
    const auto compiled = compiler.compile({"passes/red.frag", ShaderStage::Fragment, {}});
    ASSERT_FALSE(compiled.spirv.empty());
    EXPECT_EQ(compiled.spirv.front(), spirvMagic);
}

TEST_F(ShaderCompilerTest, AcceptsShadersThatEnableTheIncludeExtensionThemselves) {
    writeShader("common.glsl", "float halve(float x) { return x * 0.5; }\n");
    writeShader("self.frag", R"(#version 460
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(location = 0) out vec4 outColor;
void main() { outColor = vec4(halve(1.0)); }
)");
    ShaderCompiler compiler = makeCompiler();
    EXPECT_EQ(compiler.compile({"self.frag", ShaderStage::Fragment, {}}).spirv.front(), spirvMagic);
}

TEST_F(ShaderCompilerTest, ErrorNamesFileLineSourceAndVariant) {
    writeShader("broken.frag", R"(#version 460
layout(location = 0) out vec4 outColor;
void main() {
    vec4 color = vec4(A);
    color.x += float(B);
    outColor = colr;
}
)");
    // The defines come in as a preamble; the error must still be reported on the file's own line 6.
    const std::string message =
        compileErrorOf({"broken.frag", ShaderStage::Fragment, {{"A", "1"}, {"B", "0"}, {"C", "2"}}});

    EXPECT_EQ(message.rfind("broken.frag:6: error: 'colr' : undeclared identifier\n"
                            "    6 |     outColor = colr;\n",
                            0),
              0u)
        << message;
    EXPECT_NE(message.find("\nvariant: A=1 B=0 C=2"), std::string::npos) << message;
    // The path is relative to the shader directory, not the absolute path of the temporary directory.
    EXPECT_EQ(message.find(shaderDir().string()), std::string::npos) << message;
    EXPECT_EQ(message.find("compilation errors"), std::string::npos) << message;
}

TEST_F(ShaderCompilerTest, ErrorWithoutDefinesSaysSo) {
    writeShader("plain.frag", "#version 460\nvoid main() {\n    undefinedCall();\n}\n");
    const std::string message = compileErrorOf({"plain.frag", ShaderStage::Fragment, {}});
    EXPECT_NE(message.find("plain.frag:3: error:"), std::string::npos) << message;
    EXPECT_NE(message.find("    3 |     undefinedCall();"), std::string::npos) << message;
    EXPECT_NE(message.find("variant: (no defines)"), std::string::npos) << message;
}

TEST_F(ShaderCompilerTest, ErrorInsideAnIncludedFileNamesThatFileAndLine) {
    writeShader("inc/lighting.glsl", R"(#ifndef LIGHTING_GLSL
#define LIGHTING_GLSL
float lighting(float x) {
    return x * brightnes;
}
#endif
)");
    writeShader("lit.frag", R"(#version 460
#include "inc/lighting.glsl"
layout(location = 0) out vec4 outColor;
void main() { outColor = vec4(lighting(1.0)); }
)");
    const std::string message = compileErrorOf({"lit.frag", ShaderStage::Fragment, {{"FOG", "0"}}});

    // Exactly one error: glslang stopping inside the header must not add bogus errors in lit.frag.
    EXPECT_EQ(message, "inc/lighting.glsl:4: error: 'brightnes' : undeclared identifier\n"
                       "    4 |     return x * brightnes;\n"
                       "variant: FOG=0");
}

TEST_F(ShaderCompilerTest, MissingIncludeIsAnErrorNamingTheHeaderAndTheLine) {
    writeShader("needs.frag", "#version 460\n\n#include \"inc/missing.glsl\"\nvoid main() {}\n");
    const std::string message = compileErrorOf({"needs.frag", ShaderStage::Fragment, {}});
    EXPECT_NE(message.find("needs.frag:3: error:"), std::string::npos) << message;
    EXPECT_NE(message.find("inc/missing.glsl"), std::string::npos) << message;
    EXPECT_NE(message.find("    3 | #include \"inc/missing.glsl\""), std::string::npos) << message;
}

TEST_F(ShaderCompilerTest, MissingFileIsAnErrorNamingIt) {
    const std::string message = compileErrorOf({"nowhere/absent.frag", ShaderStage::Fragment, {}});
    EXPECT_NE(message.find("nowhere/absent.frag"), std::string::npos) << message;
}

TEST_F(ShaderCompilerTest, LinkErrorNamesTheFileAndTheVariant) {
    // Parses, but a stage without an entry point fails to link.
    writeShader("nomain.frag", "#version 460\nfloat unused() { return 1.0; }\n");
    const std::string message = compileErrorOf({"nomain.frag", ShaderStage::Fragment, {{"X", "1"}}});
    EXPECT_NE(message.find("nomain.frag: error:"), std::string::npos) << message;
    EXPECT_NE(message.find("entry point"), std::string::npos) << message;
    EXPECT_NE(message.find("variant: X=1"), std::string::npos) << message;
}

TEST_F(ShaderCompilerTest, RejectsDefinesThatWouldNotBeOneMacro) {
    writeShader("tint.frag", fragmentShader);
    EXPECT_NE(compileErrorOf({"tint.frag", ShaderStage::Fragment, {{"1TINT", "1"}}}).find("1TINT"),
              std::string::npos);
    EXPECT_NE(compileErrorOf({"tint.frag", ShaderStage::Fragment, {{"TINT", "1\n#define X 2"}}}).find("TINT"),
              std::string::npos);
}

TEST_F(ShaderCompilerTest, MovedCompilerKeepsWorking) {
    writeShader("mesh.vert", vertexShader);
    ShaderCompiler first = makeCompiler();
    ShaderCompiler second = std::move(first);
    EXPECT_EQ(second.compile({"mesh.vert", ShaderStage::Vertex, {}}).spirv.front(), spirvMagic);
    first = std::move(second);
    EXPECT_EQ(first.compile({"mesh.vert", ShaderStage::Vertex, {}}).spirv.front(), spirvMagic);
}

TEST(ShaderStageFromPath, MapsEveryStageExtensionAndNothingElse) {
    using texgraph::shaderStageFromPath;
    EXPECT_EQ(shaderStageFromPath("a/mesh.vert"), ShaderStage::Vertex);
    EXPECT_EQ(shaderStageFromPath("x.tesc"), ShaderStage::TessControl);
    EXPECT_EQ(shaderStageFromPath("x.tese"), ShaderStage::TessEvaluation);
    EXPECT_EQ(shaderStageFromPath("x.geom"), ShaderStage::Geometry);
    EXPECT_EQ(shaderStageFromPath("x.frag"), ShaderStage::Fragment);
    EXPECT_EQ(shaderStageFromPath("x.comp"), ShaderStage::Compute);
    EXPECT_EQ(shaderStageFromPath("common.glsl"), std::nullopt);
    EXPECT_EQ(shaderStageFromPath("frag"), std::nullopt);
    EXPECT_EQ(shaderStageFromPath("x.frag.bak"), std::nullopt);
}

TEST(DefaultDirectories, ShaderDirectoryComesFromTheEnvironmentWhenSet) {
    {
        const ScopedEnvironmentVariable shaderDir("TEXGRAPH_SHADER_DIR", "/somewhere/shaders");
        EXPECT_EQ(texgraph::defaultShaderDirectory(), fs::path("/somewhere/shaders"));
    }
    const ScopedEnvironmentVariable emptyShaderDir("TEXGRAPH_SHADER_DIR", "");
    EXPECT_NE(texgraph::defaultShaderDirectory(), fs::path(""));
}

TEST(DefaultDirectories, CacheDirectoryFollowsXdgCacheHomeThenHome) {
    const ScopedEnvironmentVariable home("HOME", "/home/someone");
    {
        const ScopedEnvironmentVariable xdg("XDG_CACHE_HOME", "/var/cache/someone");
        EXPECT_EQ(texgraph::defaultCacheDirectory(), fs::path("/var/cache/someone/texgraph"));
    }
    {
        const ScopedEnvironmentVariable xdg("XDG_CACHE_HOME", "");
        EXPECT_EQ(texgraph::defaultCacheDirectory(), fs::path("/home/someone/.cache/texgraph"));
    }
    const ScopedEnvironmentVariable xdg("XDG_CACHE_HOME", std::nullopt);
    EXPECT_EQ(texgraph::defaultCacheDirectory(), fs::path("/home/someone/.cache/texgraph"));
    const ScopedEnvironmentVariable noHome("HOME", std::nullopt);
    EXPECT_FALSE(texgraph::defaultCacheDirectory().empty());
}

// The repository's shaders with a fresh cache, so that a stale entry cannot hide a broken shader.
class RepositoryShaders : public ::testing::Test {
protected:
    void SetUp() override { cacheDir_ = uniqueTemporaryDirectory(); }
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(cacheDir_, ignored);
    }
    ShaderCompiler makeCompiler() const {
        return ShaderCompiler({.shaderDir = TEXGRAPH_SHADER_SOURCE_DIR, .cacheDir = cacheDir_});
    }

private:
    fs::path cacheDir_;
};

TEST_F(RepositoryShaders, EveryStageFileCompiles) {
    const fs::path shaderDir = TEXGRAPH_SHADER_SOURCE_DIR;
    ASSERT_TRUE(fs::is_directory(shaderDir)) << shaderDir;
    ShaderCompiler compiler = makeCompiler();
    int compiled = 0;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(shaderDir)) {
        const auto stage = texgraph::shaderStageFromPath(entry.path());
        if (!entry.is_regular_file() || !stage) continue;
        const std::string file = entry.path().lexically_relative(shaderDir).generic_string();
        try {
            const auto result = compiler.compile({file, *stage, {}});
            EXPECT_EQ(result.spirv.front(), spirvMagic) << file;
        } catch (const texgraph::Error& error) {
            ADD_FAILURE() << error.what();
        }
        ++compiled;
    }
    // Zero only while the repository has no stage files yet.
    RecordProperty("compiledShaders", compiled);
}

TEST_F(RepositoryShaders, EveryDeclaredVariantCompiles) {
    ShaderCompiler compiler = makeCompiler();
    for (const ShaderRequest& request : texgraph::declaredShaderVariants()) {
        if (const auto stage = texgraph::shaderStageFromPath(request.file)) {
            EXPECT_EQ(*stage, request.stage) << request.file << " is declared with another stage";
        }
        try {
            const auto result = compiler.compile(request);
            EXPECT_EQ(result.spirv.front(), spirvMagic) << request.file;
        } catch (const texgraph::Error& error) {
            ADD_FAILURE() << error.what();
        }
    }
}

} // namespace
