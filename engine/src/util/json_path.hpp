// Where a value sits in a JSON document, written the way a reader finds it: "stages[2].combine.rgb.function".
// Every message about a technique file has the form `<source>: <path>: <message>` (the path is left out for
// the document itself), so one grep of the file finds the culprit.
#pragma once

#include "texgraph/error.hpp"

#include <cstddef>
#include <string>
#include <string_view>

namespace texgraph {

std::string memberPath(const std::string& parent, std::string_view key); // "stages[0]" + "sampler"
std::string elementPath(const std::string& parent, std::size_t index);   // "stages" + 0 -> "stages[0]"

Error errorAt(const std::string& sourceName, const std::string& path, std::string_view message);

// A number as a person wrote it: the shortest decimal that reads back as the same float ("0.1", not
// "0.10000000149011612").
std::string formatNumber(float value);

} // namespace texgraph
