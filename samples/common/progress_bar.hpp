// Progress on stderr: a bar redrawn in place when stderr is a terminal; otherwise (a log, a pipe) at most
// three lines per stage, as it passes 0, 50 and 100 %, so that logs stay short. Each line says how long the
// rest of the stage will take, as the time so far predicts it, and the last how long the stage took.
#pragma once

#include <chrono>
#include <string>
#include <string_view>

namespace texgraph::program {

class ProgressBar {
public:
    explicit ProgressBar(std::string program); // the name its lines start with
    ~ProgressBar();                            // ends a bar left mid-line
    void update(std::string_view stage, double fraction);

private:
    std::string program_;
    bool terminal_;
    std::string stage_;
    std::chrono::steady_clock::time_point stageStart_;
    int lastStep_ = -1; // the last percentage (terminal) or half (log) printed for stage_
    bool open_ = false; // a bar line without its newline yet
};

} // namespace texgraph::program
