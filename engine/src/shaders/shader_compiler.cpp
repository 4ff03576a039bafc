// ShaderCompiler: reads a variant's file, keys it by its preprocessed source, and either loads the SPIR-V
// from the disk cache or compiles it with glslang and stores it there.
#include "texgraph/shader_compiler.hpp"

#include "shaders/cache_key.hpp"
#include "shaders/glslang_frontend.hpp"
#include "shaders/glslang_process.hpp"
#include "shaders/includer.hpp"
#include "shaders/read_file.hpp"
#include "shaders/shader_cache.hpp"
#include "shaders/shader_defines.hpp"
#include "texgraph/error.hpp"

#include <algorithm>
#include <utility>

namespace texgraph {
namespace fs = std::filesystem;

namespace {

// Absolute and without "." or "..", so that sourceNameFor can tell which files are inside it.
fs::path normalisedDirectory(const fs::path& directory) {
    fs::path normal = fs::absolute(directory).lexically_normal();
    if (!normal.has_filename() && normal.has_parent_path() && normal != normal.root_path())
        normal = normal.parent_path();
    return normal;
}

} // namespace

struct ShaderCompiler::Impl {
    explicit Impl(ShaderCompilerOptions options)
        : shaderDir(
              normalisedDirectory(options.shaderDir.empty() ? defaultShaderDirectory() : options.shaderDir)) {
        if (options.useCache) cache.emplace(options.cacheDir.value_or(defaultCacheDirectory()));
    }

    CompiledShader compile(const ShaderRequest& request);

    // First member: glslang stays initialised until everything else is gone.
    shader::GlslangProcess glslang;
    fs::path shaderDir;
    std::optional<shader::SpirvDiskCache> cache; // nullopt: useCache = false
    ShaderCacheStats stats;
};

CompiledShader ShaderCompiler::Impl::compile(const ShaderRequest& request) {
    shader::checkDefines(request.defines);
    const fs::path file = shaderDir / request.file;
    const std::string sourceName = shader::sourceNameFor(file, shaderDir);
    auto text = request.generatedSource ? request.generatedSource : shader::readWholeFile(file);
    if (!text) throw Error("cannot read shader " + sourceName + " (" + file.string() + ")");

    shader::ShaderIncluder includer(shaderDir);
    includer.addSource(sourceName, std::move(*text));
    const shader::GlslangInput input{.sourceName = sourceName,
                                     .text = includer.sources().find(sourceName)->second,
                                     .stage = request.stage,
                                     .preamble = shader::preambleFor(request.defines),
                                     .variant = shader::describeVariant(request.defines)};

    CompiledShader compiled;
    const std::vector<std::string> closure = includer.loadIncludeClosure(sourceName);
    compiled.cacheKey = shader::shaderCacheKey(closure, includer.sources(), request.defines, request.stage);
    if (cache) {
        if (auto cached = cache->load(compiled.cacheKey)) {
            compiled.spirv = std::move(*cached);
            compiled.fromCache = true;
            ++stats.hits;
            return compiled;
        }
    }
    compiled.spirv = shader::compileToSpirv(input, includer);
    // The closure follows #include lines as written; an include it could not see (behind a comment on the
    // same line, a line continuation) would make the key blind to that file, so such a result is not kept.
    const bool keyCoversEveryFile =
        std::all_of(includer.sources().begin(), includer.sources().end(), [&](const auto& source) {
            return std::find(closure.begin(), closure.end(), source.first) != closure.end();
        });
    if (cache && keyCoversEveryFile) cache->store(compiled.cacheKey, compiled.spirv);
    // Without a cache every compile is a miss: the counts still say how much work glslang did.
    ++stats.misses;
    return compiled;
}

ShaderCompiler::ShaderCompiler(ShaderCompilerOptions options)
    : impl_(std::make_unique<Impl>(std::move(options))) {}
ShaderCompiler::~ShaderCompiler() = default;
ShaderCompiler::ShaderCompiler(ShaderCompiler&&) noexcept = default;
ShaderCompiler& ShaderCompiler::operator=(ShaderCompiler&&) noexcept = default;

CompiledShader ShaderCompiler::compile(const ShaderRequest& request) {
    return impl_->compile(request);
}

const ShaderCacheStats& ShaderCompiler::stats() const {
    return impl_->stats;
}

const fs::path& ShaderCompiler::shaderDirectory() const {
    return impl_->shaderDir;
}

fs::path ShaderCompiler::cacheDirectory() const {
    return impl_->cache ? impl_->cache->directory() : fs::path();
}

} // namespace texgraph
