#include "texgraph/gpu/validation.hpp"

namespace texgraph {

void ValidationCounter::recordError(std::string message) {
    std::lock_guard lock(mutex_);
    ++counts_.errors;
    messages_.push_back(std::move(message));
}

void ValidationCounter::recordWarning(std::string message) {
    std::lock_guard lock(mutex_);
    ++counts_.warnings;
    messages_.push_back(std::move(message));
}

ValidationCounter::Snapshot ValidationCounter::snapshot() const {
    std::lock_guard lock(mutex_);
    return counts_;
}

std::vector<std::string> ValidationCounter::messagesSince(const Snapshot& since) const {
    std::lock_guard lock(mutex_);
    const auto first = static_cast<std::size_t>(since.total());
    if (first >= messages_.size()) return {};
    return {messages_.begin() + static_cast<std::ptrdiff_t>(first), messages_.end()};
}

} // namespace texgraph
