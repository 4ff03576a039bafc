// The command-line conventions of every texgraph program: --device, --validation, --no-cache, --cache-dir;
// exit 0 on success, 2 on a usage error (one line: the message and "see PROGRAM --help"), 1 on any other
// error (with its message). Sizes are WxH, enum values lower case with the valid ones listed on error.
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

// An image size "WxH" (each side from `smallestSide` to 16384); throws CLI::ValidationError naming `option`
// and what is wrong (the form, or the range) otherwise.
std::pair<std::uint32_t, std::uint32_t>
parseSize(const std::string& text, const std::string& option = "--size", std::uint32_t smallestSide = 1);
// The same as a CLI11 check, for options that take a size.
CLI::Validator sizeCheck(std::uint32_t smallestSide = 1);

// Parses argv with `app`, then runs `body`; maps the outcome to the exit codes above.
int run(CLI::App& app, int argc, char** argv, const std::function<void()>& body);

} // namespace texgraph::program
