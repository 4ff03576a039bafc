// Counts what VK_LAYER_KHRONOS_validation reports through the debug messenger, so that a test can fail when
// any validation message appeared while it ran. Loader chatter (e.g. "Loader Message" sent when
// VK_INSTANCE_LAYERS is set) is not a validation message and is not counted.
#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace texgraph {

class ValidationCounter {
public:
    struct Snapshot {
        std::uint32_t errors = 0;
        std::uint32_t warnings = 0;
        std::uint32_t total() const { return errors + warnings; }
    };

    void recordError(std::string message);
    void recordWarning(std::string message);

    Snapshot snapshot() const;
    // Messages recorded since `since` (a snapshot taken earlier), oldest first.
    std::vector<std::string> messagesSince(const Snapshot& since) const;

private:
    mutable std::mutex mutex_;
    Snapshot counts_;
    std::vector<std::string> messages_;
};

} // namespace texgraph
