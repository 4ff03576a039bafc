#include "run_program.hpp"

#include <array>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <gtest/gtest.h>
#include <iostream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace texgraph::testing {
namespace {

std::string shellQuote(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) {
        if (c == '\'')
            quoted += "'\\''";
        else
            quoted += c;
    }
    return quoted + "'";
}

} // namespace

ProgramResult runProgram(const std::string& program, const std::vector<std::string>& arguments,
                         const std::map<std::string, std::string>& environment,
                         const std::filesystem::path& workingDirectory) {
    // Appended piece by piece: GCC 12 warns falsely about concatenated temporaries here.
    std::string command;
    if (!workingDirectory.empty())
        command.append("cd ").append(shellQuote(workingDirectory.string())).append(" && ");
    command.append("env");
    for (const auto& [name, value] : environment)
        command.append(" ").append(name).append("=").append(shellQuote(value));
    command.append(" ").append(shellQuote(std::string(TEXGRAPH_BIN_DIR) + "/" + program));
    for (const auto& argument : arguments)
        command.append(" ").append(shellQuote(argument));
    command.append(" 2>&1 </dev/null");
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) throw std::runtime_error("cannot run " + command);
    ProgramResult result;
    std::array<char, 4096> buffer;
    while (const auto n = std::fread(buffer.data(), 1, buffer.size(), pipe))
        result.output.append(buffer.data(), n);
    const int status = pclose(pipe);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return result;
}

std::filesystem::path freshOutputDirectory(const std::string& name) {
    const auto dir = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

nlohmann::json runBenchmark(const std::string& program, std::vector<std::string> arguments) {
    const auto dir = freshOutputDirectory(program);
    const auto json = dir / "ledger.json";
    arguments.insert(arguments.end(), {"--frames", "2", "--json", json.string()});
    const auto result = runProgram(program, arguments, {{"TEXGRAPH_VALIDATION", "1"}});
    EXPECT_EQ(result.exitCode, 0) << result.output;
    EXPECT_EQ(result.output.find("validation"), std::string::npos) << result.output;
    std::cout << result.output;
    if (!std::filesystem::exists(json)) {
        ADD_FAILURE() << program << " wrote no ledger";
        return {};
    }
    std::ifstream in(json);
    return nlohmann::json::parse(in);
}

StartedProgram::StartedProgram(const std::string& program, const std::vector<std::string>& arguments,
                               const std::filesystem::path& log) {
    const std::string path = program.front() == '/' ? program : std::string(TEXGRAPH_BIN_DIR) + "/" + program;
    std::vector<std::string> owned{path};
    owned.insert(owned.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (auto& argument : owned)
        argv.push_back(argument.data());
    argv.push_back(nullptr);
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("cannot fork to start " + program);
    if (pid_ == 0) {
        setpgid(0, 0);
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
        }
        execv(path.c_str(), argv.data());
        _exit(127);
    }
    setpgid(pid_, pid_); // also here, so that the group exists before kill() whichever runs first
}

StartedProgram::~StartedProgram() {
    if (running()) kill();
}

bool StartedProgram::running() {
    if (pid_ <= 0) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == 0) return true;
    exitCode_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    pid_ = -1;
    return false;
}

void StartedProgram::kill() {
    if (pid_ <= 0) return;
    ::kill(-pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
}

} // namespace texgraph::testing
