#include "program.hpp"

#include "texgraph/error.hpp"

#include <algorithm>
#include <cctype>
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

namespace {

// One line, so that the message is what a terminal shows, not the end of the whole help.
void usageError(const CLI::App& app, std::string message) {
    std::replace(message.begin(), message.end(), '\n', ' ');
    std::cerr << app.get_name() << ": " << message << " (see " << app.get_name() << " --help)\n";
}

} // namespace

int run(CLI::App& app, int argc, char** argv, const std::function<void()>& body) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        return 0;
    } catch (const CLI::Success&) {
        return 0;
    } catch (const CLI::ParseError& e) {
        usageError(app, e.what());
        return 2;
    } catch (const std::exception& e) { // from an option's callback, e.g. --list-devices without a driver
        std::cerr << app.get_name() << ": error: " << e.what() << "\n";
        return 1;
    }
    try {
        body();
        return 0;
    } catch (const CLI::ParseError& e) { // a usage error found after parsing (options that go together)
        usageError(app, e.what());
        return 2;
    } catch (const std::exception& e) {
        std::cerr << app.get_name() << ": error: " << e.what() << "\n";
        return 1;
    }
}

namespace {

constexpr std::uint32_t kLargestSide = 16384;

// What is wrong with a size's text, or nothing.
std::string sizeProblem(const std::string& text, std::uint32_t smallestSide, std::uint32_t& w,
                        std::uint32_t& h) {
    const std::string outOfRange = "each side must be in [" + std::to_string(smallestSide) + ", " +
                                   std::to_string(kLargestSide) + "], got " + text;
    const auto x = text.find('x');
    try {
        std::size_t usedW = 0, usedH = 0;
        if (x != std::string::npos && x > 0 && x + 1 < text.size() &&
            std::isdigit(static_cast<unsigned char>(text[0])) &&
            std::isdigit(static_cast<unsigned char>(text[x + 1]))) {
            const auto width = std::stoull(text.substr(0, x), &usedW),
                       height = std::stoull(text.substr(x + 1), &usedH);
            if (usedW == x && usedH == text.size() - x - 1) {
                if (width < smallestSide || height < smallestSide || width > kLargestSide ||
                    height > kLargestSide)
                    return outOfRange;
                w = static_cast<std::uint32_t>(width);
                h = static_cast<std::uint32_t>(height);
                return {};
            }
        }
    } catch (const std::exception&) { // a number past unsigned long long
        return outOfRange;
    }
    return "expected WxH, e.g. 512x512, got \"" + text + "\"";
}

} // namespace

std::pair<std::uint32_t, std::uint32_t> parseSize(const std::string& text, const std::string& option,
                                                  std::uint32_t smallestSide) {
    std::uint32_t w = 0, h = 0;
    const std::string problem = sizeProblem(text, smallestSide, w, h);
    if (!problem.empty()) throw CLI::ValidationError(option, problem);
    return {w, h};
}

CLI::Validator sizeCheck(std::uint32_t smallestSide) {
    return CLI::Validator(
        [smallestSide](const std::string& s) {
            // CLI11 prefixes the option's name to what a check returns: say only what is wrong.
            std::uint32_t w = 0, h = 0;
            return sizeProblem(s, smallestSide, w, h);
        },
        "WxH");
}

} // namespace texgraph::program
