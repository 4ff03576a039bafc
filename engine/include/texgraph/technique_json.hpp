// Techniques as JSON files: the schema, with every field, its default and an example per feature, is
// samples/techniques/README.md. Reading checks shape, types, names and the technique's rules, and throws
// texgraph::Error naming the file and the JSON path:
//   wall.json: stages[2].combine.rgb.function: unknown function "MODULTE" (expected one of REPLACE, ...)
//   wall.json: stages[0].sampler.maxAnisotropy: expected a number, got a string
//   wall.json: stages[1]: unknown key "texure"
//   wall.json:3:14: syntax error: unexpected '}'; expected string literal
// Omitted fields keep technique.hpp's defaults, so {"stages":[{}]} is one default stage.
#pragma once

#include "texgraph/technique.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace texgraph {

// `sourceName` is how messages name the text (usually its file name). Opens no images: file textures keep
// their paths as written.
Technique parseTechnique(std::string_view jsonText, const std::string& sourceName);

// Pretty JSON with every field written, keys in schema order (stable, so files diff well). A texture writes
// only the origin its kind uses. Does not check the technique; parseTechnique(serializeTechnique(t)) == t
// for any technique that parses.
std::string serializeTechnique(const Technique& technique);

// Relative texture paths stay as written (relative to the JSON file's folder, for whoever loads them).
Technique readTechniqueFile(const std::filesystem::path& path);

// Checks the technique as reading would (so no file is written that cannot be read back), then replaces the
// file atomically.
void writeTechniqueFile(const std::filesystem::path& path, const Technique& technique);

} // namespace texgraph
