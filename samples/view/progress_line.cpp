#include "progress_line.hpp"

#include <cstdio>
#include <unistd.h>

namespace texview {
namespace {

constexpr auto kRedrawEvery = std::chrono::milliseconds(250);

} // namespace

ProgressLine::ProgressLine(std::string what, std::chrono::duration<double> quietFor)
    : what_(std::move(what)), quietFor_(quietFor), terminal_(isatty(STDERR_FILENO) != 0),
      redraw_([this] { redrawUntilFinished(); }) {}

ProgressLine::~ProgressLine() {
    stop(false);
}

void ProgressLine::update(const texgraph::LoadProgress& progress) {
    std::unique_lock lock(mutex_);
    step_ = progress.step;
    done_ = progress.done;
    total_ = progress.total;
    drawnChange_ = false;
    changed_.notify_one();
}

void ProgressLine::stop(bool loaded) {
    {
        std::unique_lock lock(mutex_);
        if (finished_) return;
        finished_ = true;
        changed_.notify_one();
    }
    redraw_.join();
    if (shown_ && !loaded) std::fputs(terminal_ ? "\n" : "", stderr);
    if (shown_ && loaded) {
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        std::fprintf(stderr, "%stexgraph-view: %s: loaded in %.1f s\n", terminal_ ? "\r\033[K" : "",
                     what_.c_str(), seconds);
    }
}

std::string ProgressLine::text() const {
    std::unique_lock lock(mutex_);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (seconds < quietFor_.count()) return "";
    const std::string count = total_ > 0 ? " " + std::to_string(done_) + "/" + std::to_string(total_) : "";
    char line[64];
    std::snprintf(line, sizeof line, " (%.1f s)", seconds);
    return what_ + ": " + step_ + count + line;
}

// Called with the lock held; a terminal gets the line redrawn in place, anything else a line per change.
void ProgressLine::draw(std::unique_lock<std::mutex>&) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (!terminal_ && drawnChange_) return;
    const std::string count = total_ > 0 ? " " + std::to_string(done_) + "/" + std::to_string(total_) : "";
    std::fprintf(stderr, "%stexgraph-view: %s: %s%s (%.1f s)%s", terminal_ ? "\r\033[K" : "", what_.c_str(),
                 step_.c_str(), count.c_str(), seconds, terminal_ ? "" : "\n");
    std::fflush(stderr);
    shown_ = true;
    drawnChange_ = true;
}

void ProgressLine::redrawUntilFinished() {
    std::unique_lock lock(mutex_);
    const auto showFrom = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(quietFor_);
    if (changed_.wait_until(lock, showFrom, [this] { return finished_; })) return;
    while (!finished_) {
        draw(lock);
        changed_.wait_for(lock, kRedrawEvery, [this] { return finished_ || !drawnChange_; });
    }
}

} // namespace texview
