#include "util/json_path.hpp"

#include <charconv>

namespace texgraph {

std::string memberPath(const std::string& parent, std::string_view key) {
    if (parent.empty()) return std::string(key);
    return parent + "." + std::string(key);
}

std::string elementPath(const std::string& parent, std::size_t index) {
    return parent + "[" + std::to_string(index) + "]";
}

Error errorAt(const std::string& sourceName, const std::string& path, std::string_view message) {
    std::string text = sourceName + ": ";
    if (!path.empty()) text += path + ": ";
    text += message;
    return Error(text);
}

std::string formatNumber(float value) {
    char digits[32];
    const auto result = std::to_chars(digits, digits + sizeof digits, value);
    return std::string(digits, result.ptr);
}

} // namespace texgraph
