// A load's progress on stderr, shown only once the load has taken longer than `quietFor` (a quick load prints
// nothing): the step, its count and the time so far, redrawn in place on a terminal, a line per change
// otherwise.
#pragma once

#include "texgraph/load_progress.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace texview {

class ProgressLine {
public:
    ProgressLine(std::string what, std::chrono::duration<double> quietFor);
    ~ProgressLine(); // stops the redraws; a shown line ends without a total (the load did not finish)
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    void update(const texgraph::LoadProgress& progress);
    texgraph::LoadProgressCallback callback() {
        return [this](const texgraph::LoadProgress& progress) { update(progress); };
    }
    // Stops the redraws and ends a shown line with the total time.
    void finish() { stop(true); }
    // What the line says now ("decoding images 3/4 (1.2 s)"), for a window to show; empty while the load is
    // still quicker than `quietFor`.
    std::string text() const;

private:
    void stop(bool loaded);
    void draw(std::unique_lock<std::mutex>& lock);
    void redrawUntilFinished();

    const std::string what_;
    const std::chrono::duration<double> quietFor_;
    const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    const bool terminal_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::string step_ = "starting";
    std::size_t done_ = 0, total_ = 0;
    bool finished_ = false, shown_ = false, drawnChange_ = false;
    std::thread redraw_; // last: it reads the members above
};

} // namespace texview
