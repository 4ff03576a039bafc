// texgraph-view run by a test as a user runs it, with the validation layers on: its linear image.
#pragma once

#include "texgraph/image.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace texgraph::testing {

// Expects no validation message in a texgraph-view run's output, and no warning line but those that hold
// `allowedWarning` (none where it is empty).
void expectCleanTexviewOutput(const std::string& output, std::string_view allowedWarning = {});

// Runs texgraph-view SCENE --out OUT (an .exr) and `arguments`; expects exit 0 and no validation message
// (nor a warning, where `allowWarnings` is false) and returns what it wrote, linear; empty after a failure.
Image texviewImage(const std::filesystem::path& scene, const std::filesystem::path& out,
                   const std::vector<std::string>& arguments, bool allowWarnings = false);

} // namespace texgraph::testing
