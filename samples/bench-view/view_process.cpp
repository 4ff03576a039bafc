#include "view_process.hpp"

#include "texgraph/error.hpp"

#include <cerrno>
#include <chrono>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ; // POSIX: the environment the child inherits

namespace texgraph {

double timeViewProcess(const std::filesystem::path& scene, const std::string& size,
                       const std::filesystem::path& cacheDir) {
    const auto viewer = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "texgraph-view";
    const std::string out = (cacheDir / "first.png").string();
    // No progress line: it would interleave with the benchmark's table.
    std::vector<std::string> arguments = {
        viewer.string(),   scene.string(),     "--out",  out, "--size", size, "--cache-dir",
        cacheDir.string(), "--progress-after", "1000000"};
    std::vector<char*> argv;
    for (auto& argument : arguments)
        argv.push_back(argument.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    const auto start = std::chrono::steady_clock::now();
    pid_t child = 0;
    const int spawned = posix_spawn(&child, viewer.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) throw Error(viewer.string() + ": cannot be started");
    int status = 0;
    while (waitpid(child, &status, 0) == -1)
        if (errno != EINTR) throw Error(viewer.string() + ": lost track of it (waitpid failed)");
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw Error(viewer.string() + " " + scene.string() + ": failed");
    return ms;
}

} // namespace texgraph
