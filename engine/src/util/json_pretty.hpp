// JSON for people to read and diff: one member per line, but an array of plain values (a colour, a plane, a
// matrix) on one line, where nlohmann's dump(indent) would spend a line per number.
#pragma once

#include "util/json_node.hpp"

#include <string>

namespace texgraph {

std::string prettyJson(const Json& value); // ends with a newline

} // namespace texgraph
