#include "shaders/includer.hpp"

#include "shaders/read_file.hpp"

#include <utility>

namespace texgraph::shader {
namespace fs = std::filesystem;

namespace {

// Guards against include cycles in files without include guards; real shaders nest a few levels at most.
constexpr std::size_t maxIncludeDepth = 32;

} // namespace

std::string sourceNameFor(const fs::path& file, const fs::path& shaderDir) {
    const fs::path normal = fs::absolute(file).lexically_normal();
    const fs::path relative = normal.lexically_relative(shaderDir);
    if (!relative.empty() && *relative.begin() != "..") return relative.generic_string();
    return normal.string();
}

ShaderIncluder::ShaderIncluder(fs::path shaderDir) : shaderDir_(std::move(shaderDir)) {}

void ShaderIncluder::addSource(const std::string& name, std::string text) {
    sources_[name] = std::move(text);
}

fs::path ShaderIncluder::pathOf(const std::string& sourceName) const {
    const fs::path path(sourceName);
    return path.is_absolute() ? path : shaderDir_ / path;
}

glslang::TShader::Includer::IncludeResult*
ShaderIncluder::includeLocal(const char* headerName, const char* includerName, std::size_t depth) {
    return includeFile(pathOf(includerName).parent_path() / headerName, depth);
}

glslang::TShader::Includer::IncludeResult*
ShaderIncluder::includeSystem(const char* headerName, const char* /*includerName*/, std::size_t depth) {
    return includeFile(shaderDir_ / headerName, depth);
}

glslang::TShader::Includer::IncludeResult* ShaderIncluder::includeFile(const fs::path& file,
                                                                       std::size_t depth) {
    // nullptr makes glslang report "Could not process include directive for header name: ..." at the
    // #include line, which names both the including file and the missing header.
    if (depth > maxIncludeDepth) return nullptr;
    const std::string name = sourceNameFor(file, shaderDir_);
    auto known = sources_.find(name);
    if (known == sources_.end()) {
        auto text = readWholeFile(file);
        if (!text) return nullptr;
        known = sources_.emplace(name, std::move(*text)).first;
    }
    // std::map never moves its elements, so the text stays where glslang was told it is.
    const std::string& text = known->second;
    return new IncludeResult(name, text.data(), text.size(), nullptr);
}

void ShaderIncluder::releaseInclude(IncludeResult* result) {
    delete result;
}

} // namespace texgraph::shader
