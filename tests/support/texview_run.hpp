// texgraph-view run by a test as a user runs it, with the validation layers on: its linear image.
#pragma once

#include "texgraph/image.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace texgraph::testing {

// Runs texgraph-view SCENE --out OUT (an .exr) and `arguments`; expects exit 0 and no validation message
// (nor a warning, where `allowWarnings` is false) and returns what it wrote, linear; empty after a failure.
Image texviewImage(const std::filesystem::path& scene, const std::filesystem::path& out,
                   const std::vector<std::string>& arguments, bool allowWarnings = false);

} // namespace texgraph::testing
