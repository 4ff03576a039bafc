// Where the engine looks for its shaders and where it keeps compiled SPIR-V by default.
#include "texgraph/shader_compiler.hpp"

#include <cstdlib>
#include <dlfcn.h>
#include <string>
#include <system_error>
#include <unistd.h>

#ifndef TEXGRAPH_SOURCE_SHADER_DIR
#error                                                                                                       \
    "TEXGRAPH_SOURCE_SHADER_DIR must name the source tree's shaders/ directory (engine/CMakeLists.txt sets it)"
#endif

namespace texgraph {
namespace fs = std::filesystem;

namespace {

// An environment variable's value, or nullopt when it is unset or empty (an empty value means "not set" for
// every variable read here).
std::optional<std::string> environmentValue(const char* name) {
    const char* value = std::getenv(name);
    if (value == nullptr || *value == '\0') return std::nullopt;
    return std::string(value);
}

bool isDirectory(const fs::path& path) {
    std::error_code error;
    return fs::is_directory(path, error);
}

// The shaders an installed engine carries: `cmake --install` puts the library in <prefix>/<libdir> and the
// shaders in <prefix>/share/texgraph/shaders. <libdir> is usually "lib", but GNUInstallDirs makes it
// "lib/<multiarch>" for a /usr prefix on Debian, hence the second candidate.
std::optional<fs::path> installedShaderDirectory() {
    Dl_info info{};
    // Any function defined in the core library gives dladdr the file the library was loaded from.
    if (dladdr(reinterpret_cast<const void*>(&defaultShaderDirectory), &info) == 0 ||
        info.dli_fname == nullptr)
        return std::nullopt;
    std::error_code error;
    const fs::path library = fs::weakly_canonical(fs::path(info.dli_fname), error);
    if (error) return std::nullopt;
    const fs::path libraryDir = library.parent_path();
    for (const fs::path& candidate : {libraryDir / ".." / "share" / "texgraph" / "shaders",
                                      libraryDir / ".." / ".." / "share" / "texgraph" / "shaders"}) {
        if (isDirectory(candidate)) return candidate.lexically_normal();
    }
    return std::nullopt;
}

} // namespace

fs::path defaultShaderDirectory() {
    if (const auto fromEnvironment = environmentValue("TEXGRAPH_SHADER_DIR")) return *fromEnvironment;
    if (const auto installed = installedShaderDirectory()) return *installed;
    return TEXGRAPH_SOURCE_SHADER_DIR;
}

fs::path defaultCacheDirectory() {
    // The XDG base directory specification says a relative XDG_CACHE_HOME is invalid and must be ignored.
    if (const auto xdgCache = environmentValue("XDG_CACHE_HOME");
        xdgCache && fs::path(*xdgCache).is_absolute())
        return fs::path(*xdgCache) / "texgraph";
    if (const auto home = environmentValue("HOME")) return fs::path(*home) / ".cache" / "texgraph";
    // No home directory (e.g. a service account): a per-user directory under the temporary directory.
    return fs::temp_directory_path() / ("texgraph-cache-" + std::to_string(::getuid()));
}

} // namespace texgraph
