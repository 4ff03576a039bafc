// Runs a program as a child process, its output (stdout and stderr) into a log file, so that a benchmark
// that crashes or fails is reported by name and does not take texgraph-bench down.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace texbench {

// The exit status (128 + the signal for a killed child, 127 when it cannot be run). A bare name is looked up
// in PATH. Throws texgraph::Error if it cannot be started.
int runChild(const std::filesystem::path& program, const std::vector<std::string>& arguments,
             const std::map<std::string, std::string>& environment, const std::filesystem::path& log);

} // namespace texbench
