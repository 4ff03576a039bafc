// Resolves `#include` for glslang (GL_GOOGLE_include_directive) from files under the shader directory and
// remembers every source text it handed out, so that error messages can quote the offending line of whichever
// file it is in.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <glslang/Public/ShaderLang.h>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace texgraph::shader {

// Source name -> text, for every file glslang has seen in one compile.
using SourceTexts = std::map<std::string, std::string, std::less<>>;

// The name glslang gets for a file, and so the name in its messages and in the preprocessed text: relative to
// the shader directory (generic separators) when inside it, else absolute. Relative names keep cache keys the
// same wherever the shaders are installed and keep messages short.
std::string sourceNameFor(const std::filesystem::path& file, const std::filesystem::path& shaderDir);

class ShaderIncluder : public glslang::TShader::Includer {
public:
    // shaderDir must be absolute and normalised.
    explicit ShaderIncluder(std::filesystem::path shaderDir);

    // Registers the top-level file, which the compiler reads itself.
    void addSource(const std::string& name, std::string text);
    // Reads every file `root` (registered) can include, following each #include line whether or not a
    // conditional would skip it, and returns their names in the order found, root first; a header that
    // resolves to no file appears as "missing: <header>". The texts land in sources(), where the compile
    // that may follow reads them: what a cache key hashes is what glslang compiles, and no glslang is
    // needed to find it.
    std::vector<std::string> loadIncludeClosure(const std::string& root);
    const SourceTexts& sources() const { return sources_; }

    // #include "x": relative to the including file's directory (glslang falls back to includeSystem).
    IncludeResult* includeLocal(const char* headerName, const char* includerName, std::size_t depth) override;
    // #include <x>: relative to the shader directory.
    IncludeResult* includeSystem(const char* headerName, const char* includerName,
                                 std::size_t depth) override;
    void releaseInclude(IncludeResult* result) override;

private:
    std::filesystem::path pathOf(const std::string& sourceName) const;
    IncludeResult* includeFile(const std::filesystem::path& file, std::size_t depth);
    // The source name of `file`, its text read into sources_ unless already there; nothing when it cannot
    // be read. What glslang includes and what the cache key hashes both come through here.
    std::optional<std::string> load(const std::filesystem::path& file);

    std::filesystem::path shaderDir_;
    // Texts are kept for the whole compile: glslang reads them until releaseInclude, the error formatter
    // after. Preprocessing and parsing both include the same files; the second pass reuses the first pass's
    // text, so the source that was hashed is exactly the source that is compiled.
    SourceTexts sources_;
};

} // namespace texgraph::shader
