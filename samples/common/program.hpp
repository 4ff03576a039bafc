// The command-line conventions of every texgraph program: --device, --validation, --no-cache, --cache-dir;
// exit 0 on success, 2 on a usage error (with the usage text), 1 on any other error (with its message).
#pragma once

#include "texgraph/error.hpp"
#include "texgraph/gpu/engine.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace texgraph::program {

// The command-line flags every program takes for its engine.
struct EngineFlags {
    std::string deviceName;
    bool validation = false;
    bool noCache = false;
    std::string cacheDir;
    // Set by programs that open a window, not by the command line.
    std::vector<std::string> instanceExtensions;
    bool presentation = false;
};

void addEngineFlags(CLI::App& app, EngineFlags& flags);

// The engine a program's flags ask for.
std::unique_ptr<Engine> createEngine(const EngineFlags& flags);
// The on-disk cache the flags name (--cache-dir, else the default), or nothing with --no-cache.
std::optional<std::filesystem::path> cacheDirectory(const EngineFlags& flags);

// An image size "WxH" (1 to 16384 each); throws CLI::ValidationError naming `option` otherwise.
std::pair<std::uint32_t, std::uint32_t> parseSize(const std::string& text,
                                                  const std::string& option = "--size");
// The same as a CLI11 check, for options that take a size.
CLI::Validator sizeCheck();

// Parses argv with `app`, then runs `body`; maps the outcome to the exit codes above.
int run(CLI::App& app, int argc, char** argv, const std::function<void()>& body);

} // namespace texgraph::program
