#include "texgraph/technique_json.hpp"

#include "technique/technique_from_json.hpp"
#include "technique/technique_to_json.hpp"
#include "technique/technique_validation.hpp"
#include "texgraph/atomic_file.hpp"
#include "util/json_pretty.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <span>
#include <sstream>

namespace texgraph {
namespace {

// nlohmann's messages start with "[json.exception.<kind>.<id>] ", which says nothing to a technique's author.
std::string withoutExceptionId(const std::string& message) {
    const std::size_t end = message.find("] ");
    return message.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? message.substr(end + 2)
                                                                                 : message;
}

// "<source>:<line>:<column>: syntax error: <what>", the position editors and compilers use. nlohmann reports
// the byte count read up to and including the offending character.
Error syntaxError(const nlohmann::json::parse_error& error, std::string_view text,
                  const std::string& sourceName) {
    const std::size_t offset = std::min<std::size_t>(error.byte > 0 ? error.byte - 1 : 0, text.size());
    const std::size_t lineStart = text.substr(0, offset).rfind('\n');
    const std::size_t line =
        1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + offset, '\n'));
    const std::size_t column = lineStart == std::string_view::npos ? offset + 1 : offset - lineStart;
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line 3, column 14: syntax error
    // while parsing object - unexpected '}'; expected string literal"; keep what follows the " - ".
    std::string detail = withoutExceptionId(error.what());
    if (const std::size_t dash = detail.find(" - "); dash != std::string::npos)
        detail = detail.substr(dash + 3);
    return Error(sourceName + ":" + std::to_string(line) + ":" + std::to_string(column) +
                 ": syntax error: " + detail);
}

} // namespace

Technique parseTechnique(std::string_view jsonText, const std::string& sourceName) {
    Json document;
    try {
        document = Json::parse(jsonText.begin(), jsonText.end());
    } catch (const nlohmann::json::parse_error& error) {
        throw syntaxError(error, jsonText, sourceName);
    } catch (const nlohmann::json::exception& error) {
        // Valid syntax nlohmann cannot hold, such as 1e999 ("number overflow"); it gives no position.
        throw Error(sourceName + ": invalid JSON: " + withoutExceptionId(error.what()));
    }
    Technique technique = techniqueFromJson(JsonNode(document, sourceName, ""));
    validateTechnique(technique, sourceName);
    return technique;
}

std::string serializeTechnique(const Technique& technique) {
    return prettyJson(techniqueToJson(technique));
}

Technique readTechniqueFile(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw Error(path.string() + ": cannot open technique file: " + std::strerror(errno));
    std::ostringstream text;
    text << file.rdbuf();
    if (file.bad()) throw Error(path.string() + ": cannot read technique file");
    return parseTechnique(text.str(), path.string());
}

void writeTechniqueFile(const std::filesystem::path& path, const Technique& technique) {
    validateTechnique(technique, path.string());
    const std::string text = serializeTechnique(technique);
    writeFileAtomically(path, std::as_bytes(std::span(text.data(), text.size())));
}

} // namespace texgraph
