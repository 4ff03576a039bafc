#include "program.hpp"

#include "texgraph/error.hpp"

#include <iostream>

namespace texgraph::program {

void addEngineFlags(CLI::App& app, EngineFlags& flags) {
    app.add_option("--device", flags.deviceName,
                   "Vulkan device to use (substring of its name); default lavapipe");
    app.add_flag("--validation", flags.validation,
                 "Enable the Vulkan validation layer (also TEXGRAPH_VALIDATION=1)");
    app.add_flag("--no-cache", flags.noCache,
                 "Bypass the on-disk caches (shaders, pipelines, prefiltered environments)");
    app.add_option("--cache-dir", flags.cacheDir, "Cache directory (default $XDG_CACHE_HOME/texgraph)");
    app.add_flag_callback(
        "--list-devices",
        [] {
            for (const auto& name : listDeviceNames())
                std::cout << name << "\n";
            throw CLI::Success(); // done: nothing else to run
        },
        "Print the Vulkan devices available and exit");
}

namespace {

EngineOptions engineOptions(const EngineFlags& flags) {
    EngineOptions options{.context = {.deviceName = flags.deviceName,
                                      .instanceExtensions = flags.instanceExtensions,
                                      .presentation = flags.presentation},
                          .cacheDir = flags.cacheDir,
                          .useCache = !flags.noCache};
    if (flags.validation) options.context.validation = true;
    return options;
}

} // namespace

std::unique_ptr<Engine> createEngine(const EngineFlags& flags) {
    return std::make_unique<Engine>(engineOptions(flags));
}

std::optional<std::filesystem::path> cacheDirectory(const EngineFlags& flags) {
    if (flags.noCache) return std::nullopt;
    return cacheDirectoryOf(engineOptions(flags));
}

int run(CLI::App& app, int argc, char** argv, const std::function<void()>& body) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        return 0;
    } catch (const CLI::Success&) {
        return 0;
    } catch (const CLI::ParseError& e) {
        std::cerr << app.get_name() << ": " << e.what() << "\n\n" << app.help();
        return 2;
    } catch (const std::exception& e) { // from an option's callback, e.g. --list-devices without a driver
        std::cerr << app.get_name() << ": error: " << e.what() << "\n";
        return 1;
    }
    try {
        body();
        return 0;
    } catch (const std::exception& e) {
        std::cerr << app.get_name() << ": error: " << e.what() << "\n";
        return 1;
    }
}

std::pair<std::uint32_t, std::uint32_t> parseSize(const std::string& text, const std::string& option) {
    const auto x = text.find('x');
    try {
        std::size_t usedW = 0, usedH = 0;
        if (x != std::string::npos && x > 0 && x + 1 < text.size()) {
            const auto w = std::stoul(text.substr(0, x), &usedW), h = std::stoul(text.substr(x + 1), &usedH);
            if (usedW == x && usedH == text.size() - x - 1 && w >= 1 && h >= 1 && w <= 16384 && h <= 16384)
                return {static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)};
        }
    } catch (const std::exception&) {
    }
    throw CLI::ValidationError(option, "expected WxH, e.g. 512x512, got \"" + text + "\"");
}

CLI::Validator sizeCheck() {
    return CLI::Validator(
        [](const std::string& s) {
            // CLI11 prefixes the option's name to what a check returns: say only what is wrong.
            try {
                parseSize(s);
                return std::string();
            } catch (const CLI::ValidationError&) {
                return "expected WxH, e.g. 512x512, got \"" + s + "\"";
            }
        },
        "WxH");
}

} // namespace texgraph::program
