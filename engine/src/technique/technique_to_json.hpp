// Technique -> JSON in the schema of samples/techniques/README.md, every field written, keys in schema order.
// A texture writes only the origin its kind uses ("file", "procedural" or "pass").
#pragma once

#include "texgraph/technique.hpp"
#include "util/json_node.hpp"

namespace texgraph {

Json techniqueToJson(const Technique& technique);

} // namespace texgraph
