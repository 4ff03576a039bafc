// GLSL under shaders/ compiled at run time by glslang, with #include and per-variant defines, into SPIR-V.
// Results are cached on disk, keyed by a hash of (source after includes, defines, stage, glslang version), in
// $XDG_CACHE_HOME/texgraph (or ~/.cache/texgraph) unless told otherwise. No Vulkan device is needed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace texgraph {

enum class ShaderStage { Vertex, TessControl, TessEvaluation, Geometry, Fragment, Compute };

// Stage from a file name's extension: .vert .tesc .tese .geom .frag .comp; nullopt for others (e.g. .glsl).
std::optional<ShaderStage> shaderStageFromPath(const std::filesystem::path& path);

struct ShaderDefine {
    std::string name;
    std::string value = "1";
    bool operator==(const ShaderDefine&) const = default;
};

// One shader variant: a file under the shader directory, its stage, and its defines.
struct ShaderRequest {
    std::string file; // relative to the shader directory, e.g. "mesh.vert"
    ShaderStage stage = ShaderStage::Vertex;
    std::vector<ShaderDefine> defines;
    // Set for generated shaders: the source itself, with `file` as its name in messages (it need not exist;
    // its folder, relative to the shader directory, is where its relative #includes resolve).
    std::optional<std::string> generatedSource;
};

struct CompiledShader {
    std::vector<std::uint32_t> spirv;
    std::string cacheKey; // hex digest
    bool fromCache = false;
};

struct ShaderCompilerOptions {
    std::filesystem::path shaderDir;               // empty: defaultShaderDirectory()
    std::optional<std::filesystem::path> cacheDir; // unset: defaultCacheDirectory()
    bool useCache = true;                          // false: --no-cache, never read or write the disk cache
};

// The directory the engine's own shaders are in: $TEXGRAPH_SHADER_DIR if set, else
// <libdir>/../share/texgraph/ shaders next to the installed library, else the source tree's shaders/.
std::filesystem::path defaultShaderDirectory();
// $XDG_CACHE_HOME/texgraph, else $HOME/.cache/texgraph.
std::filesystem::path defaultCacheDirectory();

struct ShaderCacheStats {
    int hits = 0;
    int misses = 0;
};

class ShaderCompiler {
public:
    explicit ShaderCompiler(ShaderCompilerOptions options = {});
    ~ShaderCompiler();
    ShaderCompiler(ShaderCompiler&&) noexcept;
    ShaderCompiler& operator=(ShaderCompiler&&) noexcept;
    ShaderCompiler(const ShaderCompiler&) = delete;
    ShaderCompiler& operator=(const ShaderCompiler&) = delete;

    // Compiles (or loads from the cache). Throws texgraph::Error on failure; the message names the file,
    // the line, the offending source line and the variant's defines, e.g.
    //   shaders/lit.frag:12: error: 'colr' : undeclared identifier
    //       12 |     outColor = colr;
    //   variant: TEXGRAPH_STAGES=2 TEXGRAPH_FOG=0
    CompiledShader compile(const ShaderRequest& request);

    const ShaderCacheStats& stats() const;
    const std::filesystem::path& shaderDirectory() const;
    // The cache directory in use, or empty when the cache is off.
    std::filesystem::path cacheDirectory() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The engine's own shader variants, declared so that a test can compile every one without a device.
std::vector<ShaderRequest> declaredShaderVariants();

} // namespace texgraph
