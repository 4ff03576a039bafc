#include "util/json_pretty.hpp"

#include <algorithm>

namespace texgraph {
namespace {

constexpr int kIndent = 2;

bool isContainer(const Json& value) {
    return value.is_array() || value.is_object();
}

void write(const Json& value, int depth, std::string& out) {
    const std::string inner(static_cast<std::size_t>((depth + 1) * kIndent), ' ');
    const std::string outer(static_cast<std::size_t>(depth * kIndent), ' ');
    if (value.is_object() && !value.empty()) {
        out += "{\n";
        bool first = true;
        for (const auto& [key, member] : value.items()) {
            out += (first ? "" : ",\n") + inner + Json(key).dump() + ": ";
            write(member, depth + 1, out);
            first = false;
        }
        out += "\n" + outer + "}";
    } else if (value.is_array() && std::any_of(value.begin(), value.end(), isContainer)) {
        out += "[\n";
        for (std::size_t i = 0; i < value.size(); ++i) {
            out += (i == 0 ? "" : ",\n") + inner;
            write(value[i], depth + 1, out);
        }
        out += "\n" + outer + "]";
    } else if (value.is_array()) {
        out += "[";
        for (std::size_t i = 0; i < value.size(); ++i)
            out += (i == 0 ? "" : ", ") + value[i].dump();
        out += "]";
    } else {
        out += value.dump(); // scalars, {}: nlohmann's escaping and shortest round-trip numbers
    }
}

} // namespace

std::string prettyJson(const Json& value) {
    std::string out;
    write(value, 0, out);
    return out + "\n";
}

} // namespace texgraph
