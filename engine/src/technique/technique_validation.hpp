// The rules of a technique that its data types cannot express: scales of 1, 2 or 4, alpha-only operands and
// functions, TEXTUREn naming a stage of its own chain, pass textures naming an extra pass, no cycle between
// extra passes, anisotropy in [1, 16]. Errors name the field by its JSON path, as the parser's do, so a
// technique read from a file and one built in code report alike.
#pragma once

#include "texgraph/technique.hpp"

#include <string>

namespace texgraph {

// Throws texgraph::Error "<sourceName>: <path>: <what is wrong>" for the first rule broken.
void validateTechnique(const Technique& technique, const std::string& sourceName);

} // namespace texgraph
