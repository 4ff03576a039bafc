#include "texgraph/gpu/gpu_timer.hpp"

#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"

namespace texgraph {

GpuTimer::GpuTimer(const Context& context, std::uint32_t maxScopes)
    : context_(&context), capacity_(maxScopes), periodNs_(context.capabilities().timestampPeriodNs) {
    if (!context.capabilities().timestamps) throw Error("the device's graphics queue has no timestamps");
    pool_ =
        vk::raii::QueryPool(context.device(), vk::QueryPoolCreateInfo{.queryType = vk::QueryType::eTimestamp,
                                                                      .queryCount = 2 * maxScopes});
}

void GpuTimer::reset(const vk::raii::CommandBuffer& cmd) {
    cmd.resetQueryPool(*pool_, 0, 2 * capacity_);
    scopes_ = 0;
}

std::uint32_t GpuTimer::begin(const vk::raii::CommandBuffer& cmd, std::string_view name) {
    if (scopes_ >= capacity_) throw Error("GpuTimer: more than " + std::to_string(capacity_) + " scopes");
    const std::uint32_t scope = scopes_++;
    if (names_.size() < scopes_) names_.emplace_back();
    names_[scope].assign(name);
    // ALL_COMMANDS waits for earlier work, so the scope starts when the previous pass has finished.
    cmd.writeTimestamp2(vk::PipelineStageFlagBits2::eAllCommands, *pool_, 2 * scope);
    return scope;
}

void GpuTimer::end(const vk::raii::CommandBuffer& cmd, std::uint32_t scope) {
    cmd.writeTimestamp2(vk::PipelineStageFlagBits2::eAllCommands, *pool_, 2 * scope + 1);
}

std::vector<GpuTimer::Scope> GpuTimer::results() const {
    std::vector<Scope> scopes;
    if (scopes_ == 0) return scopes;
    const auto count = 2 * scopes_;
    const auto [result, stamps] =
        pool_.getResults<std::uint64_t>(0, count, count * sizeof(std::uint64_t), sizeof(std::uint64_t),
                                        vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
    if (result != vk::Result::eSuccess) throw Error("GpuTimer: timestamp results unavailable");
    for (std::size_t i = 0; i < scopes_; ++i)
        scopes.push_back(
            {names_[i], static_cast<double>(stamps[2 * i + 1] - stamps[2 * i]) * periodNs_ * 1e-6});
    return scopes;
}

} // namespace texgraph
