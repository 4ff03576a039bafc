#include "shaders/glslang_log.hpp"

#include <array>
#include <charconv>
#include <optional>
#include <regex>
#include <vector>

namespace texgraph::shader {

namespace {

std::vector<std::string_view> splitLines(std::string_view text) {
    std::vector<std::string_view> lines;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        lines.push_back(text.substr(0, end));
        if (end == std::string_view::npos) break;
        text.remove_prefix(end + 1);
    }
    return lines;
}

std::string_view trimTrailingSpace(std::string_view line) {
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r' || line.back() == '\t'))
        line.remove_suffix(1);
    return line;
}

// The message after "ERROR: ", or nullopt for warnings, notes and blank lines.
std::optional<std::string_view> errorMessageOf(std::string_view line) {
    static constexpr std::array<std::string_view, 2> errorPrefixes{"ERROR: ", "INTERNAL ERROR: "};
    for (const std::string_view prefix : errorPrefixes)
        if (line.starts_with(prefix)) return line.substr(prefix.size());
    return std::nullopt;
}

// glslang's summaries ("2 compilation errors.  No code generated.") and its note that it stopped after the
// first error repeat nothing the reader needs.
bool isSummary(std::string_view message) {
    static const std::regex summary(R"(^\d+ compilation errors?\..*|.*: '' : compilation terminated$)");
    return std::regex_match(message.begin(), message.end(), summary);
}

std::optional<std::string_view> lineOfText(std::string_view text, std::string_view lineDigits) {
    std::size_t lineNumber = 0;
    const auto [end, error] =
        std::from_chars(lineDigits.data(), lineDigits.data() + lineDigits.size(), lineNumber);
    if (error != std::errc() || lineNumber < 1) return std::nullopt;
    const std::vector<std::string_view> lines = splitLines(text);
    if (lineNumber > lines.size()) return std::nullopt;
    return trimTrailingSpace(lines[lineNumber - 1]);
}

} // namespace

std::string formatGlslangErrors(std::string_view infoLog, const SourceTexts& sources,
                                std::string_view fileName, std::string_view variant) {
    // "<source name>:<line>: <message>"; the name is matched lazily so that a ':' in the message stays there.
    static const std::regex located(R"(^(.+?):(\d+): (.*)$)");
    std::string report;
    for (const std::string_view rawLine : splitLines(infoLog)) {
        const auto message = errorMessageOf(trimTrailingSpace(rawLine));
        if (!message || isSummary(*message)) continue;
        std::match_results<std::string_view::const_iterator> parts;
        if (!std::regex_match(message->begin(), message->end(), parts, located)) {
            report.append(fileName).append(": error: ").append(*message).append("\n");
            continue;
        }
        const std::string sourceName = parts[1].str();
        const std::string lineNumber = parts[2].str();
        report.append(sourceName + ":" + lineNumber + ": error: " + parts[3].str() + "\n");
        const auto source = sources.find(sourceName);
        if (source == sources.end()) continue;
        if (const auto text = lineOfText(source->second, lineNumber))
            report.append("    " + lineNumber + " | ").append(*text).append("\n");
    }
    if (report.empty()) {
        const std::string_view rawLog = trimTrailingSpace(infoLog);
        report.append(fileName).append(": error: glslang failed");
        if (!rawLog.empty()) report.append(": ").append(rawLog);
        report.append("\n");
    }
    report.append("variant: ").append(variant);
    return report;
}

} // namespace texgraph::shader
