// Technique JSON -> Technique: the document's shape, types and names (samples/techniques/README.md). Every
// omitted field keeps technique.hpp's default. Meaning across fields (stage counts, pass names, cycles) is
// checked afterwards by validateTechnique.
#pragma once

#include "texgraph/technique.hpp"
#include "util/json_node.hpp"

namespace texgraph {

Technique techniqueFromJson(const JsonNode& document);

} // namespace texgraph
