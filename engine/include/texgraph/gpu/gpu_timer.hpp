// Frame timing for benchmarks: GPU timestamps around whole passes, and wall-clock time. Timestamps are
// written outside render passes, where they agree with host time; inside one, lavapipe measures one tile.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

namespace texgraph {

class Context;

class GpuTimer {
public:
    GpuTimer(const Context& context, std::uint32_t maxScopes);

    // Call once per command buffer before the first scope.
    void reset(const vk::raii::CommandBuffer& cmd);
    // Opens a named scope; record the pass, then call end. Returns the scope index. The names' storage is
    // reused from frame to frame.
    std::uint32_t begin(const vk::raii::CommandBuffer& cmd, std::string_view name);
    void end(const vk::raii::CommandBuffer& cmd, std::uint32_t scope);

    struct Scope {
        std::string name;
        double milliseconds;
    };
    // After the command buffer completed: the duration of every scope, in order.
    std::vector<Scope> results() const;

private:
    const Context* context_;
    vk::raii::QueryPool pool_{nullptr};
    std::uint32_t capacity_;
    std::vector<std::string> names_; // [0, scopes_) are this command buffer's
    std::uint32_t scopes_ = 0;
    double periodNs_;
};

// Host time of a block of work, for the wall-clock side of every measurement.
class WallClock {
public:
    WallClock() : start_(std::chrono::steady_clock::now()) {}
    double elapsedMs() const {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    std::chrono::steady_clock::time_point start_;
};

} // namespace texgraph
