// Runs one of the project's executables as a user would, with extra environment variables, and captures its
// exit code and combined output.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace texgraph::testing {

struct ProgramResult {
    int exitCode = -1;
    std::string output; // stdout and stderr together
};

// `program` is a file name in the build's bin/ folder; arguments are shell-quoted here. It runs in
// `workingDirectory` when one is given, else in the test's.
ProgramResult runProgram(const std::string& program, const std::vector<std::string>& arguments,
                         const std::map<std::string, std::string>& environment = {},
                         const std::filesystem::path& workingDirectory = {});

// Runs a benchmark program with validation on, two timed frames and --json into a fresh folder, expects a
// clean exit without a validation message, and returns its ledger (empty after a failure, which it reports).
nlohmann::json runBenchmark(const std::string& program, std::vector<std::string> arguments);

// A program started without waiting for it, in a process group of its own (so that killing it kills the
// children it started too), its output going to a log file. Killed when destroyed if still running.
class StartedProgram {
public:
    // `program` is a file name in the build's bin/ folder, or an absolute path.
    StartedProgram(const std::string& program, const std::vector<std::string>& arguments,
                   const std::filesystem::path& log);
    ~StartedProgram();
    StartedProgram(const StartedProgram&) = delete;
    StartedProgram& operator=(const StartedProgram&) = delete;
    bool running();
    int pid() const { return pid_; }
    // Its exit status once it has ended by itself (-1 while running, killed or killed by a signal).
    int exitCode() const { return exitCode_; }
    // SIGKILL to the whole group, as a power cut or an OOM kill would end it; waits for it.
    void kill();

private:
    int pid_ = -1;
    int exitCode_ = -1;
};

// An empty folder `name` under the test output folder, for a program's outputs.
std::filesystem::path freshOutputDirectory(const std::string& name);

} // namespace texgraph::testing
