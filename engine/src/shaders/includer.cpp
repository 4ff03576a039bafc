#include "shaders/includer.hpp"

#include "shaders/read_file.hpp"

#include <algorithm>
#include <optional>
#include <set>
#include <string_view>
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

std::optional<std::string> ShaderIncluder::load(const fs::path& file) {
    std::string name = sourceNameFor(file, shaderDir_);
    if (!sources_.contains(name)) {
        auto text = readWholeFile(file);
        if (!text) return std::nullopt;
        sources_.emplace(name, std::move(*text));
    }
    return name;
}

glslang::TShader::Includer::IncludeResult* ShaderIncluder::includeFile(const fs::path& file,
                                                                       std::size_t depth) {
    // nullptr makes glslang report "Could not process include directive for header name: ..." at the
    // #include line, which names both the including file and the missing header.
    if (depth > maxIncludeDepth) return nullptr;
    const auto name = load(file);
    if (!name) return nullptr;
    // std::map never moves its elements, so the text stays where glslang was told it is.
    const std::string& text = sources_.find(*name)->second;
    return new IncludeResult(*name, text.data(), text.size(), nullptr);
}

namespace {

// The header a line includes and whether it was written <header> (the shader directory only); nothing for
// any other line.
std::optional<std::pair<std::string, bool>> includedHeader(std::string_view line) {
    const auto skipSpace = [&] {
        while (!line.empty() && (line.front() == ' ' || line.front() == '\t'))
            line.remove_prefix(1);
    };
    skipSpace();
    if (line.empty() || line.front() != '#') return std::nullopt;
    line.remove_prefix(1);
    skipSpace();
    if (!line.starts_with("include")) return std::nullopt;
    line.remove_prefix(7);
    skipSpace();
    if (line.empty() || (line.front() != '"' && line.front() != '<')) return std::nullopt;
    const bool system = line.front() == '<';
    const auto end = line.find(system ? '>' : '"', 1);
    if (end == std::string_view::npos) return std::nullopt;
    return std::pair(std::string(line.substr(1, end - 1)), system);
}

} // namespace

std::vector<std::string> ShaderIncluder::loadIncludeClosure(const std::string& root) {
    std::vector<std::string> order{root};
    std::set<std::string, std::less<>> seen{root};
    for (std::size_t i = 0; i < order.size(); ++i) {
        const auto known = sources_.find(order[i]);
        if (known == sources_.end()) continue; // a "missing:" entry
        const fs::path directory = pathOf(order[i]).parent_path();
        std::string_view text = known->second; // map elements never move: the view stays valid
        while (!text.empty()) {
            const auto lineEnd = std::min(text.find('\n'), text.size());
            const auto header = includedHeader(text.substr(0, lineEnd));
            text.remove_prefix(std::min(lineEnd + 1, text.size()));
            if (!header) continue;
            // As glslang resolves it: "x" next to the including file, then in the shader directory.
            std::vector<fs::path> candidates;
            if (!header->second) candidates.push_back(directory / header->first);
            candidates.push_back(shaderDir_ / header->first);
            std::string found = "missing: " + header->first;
            for (const fs::path& candidate : candidates)
                if (const auto name = load(candidate)) {
                    found = *name;
                    break;
                }
            if (seen.insert(found).second) order.push_back(found);
        }
    }
    return order;
}

void ShaderIncluder::releaseInclude(IncludeResult* result) {
    delete result;
}

} // namespace texgraph::shader
