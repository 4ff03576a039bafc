// Whole-file reads for the shader loader, the includer and the SPIR-V cache, which all treat an unreadable
// file as "not there" and decide themselves what that means.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace texgraph::shader {

// The file's bytes, or nullopt when it is not a readable regular file.
std::optional<std::string> readWholeFile(const std::filesystem::path& path);

} // namespace texgraph::shader
