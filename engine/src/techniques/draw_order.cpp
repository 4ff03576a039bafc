#include "texgraph/gpu/draw_order.hpp"

#include "texgraph/error.hpp"
#include "util/mix_bits.hpp"

#include <algorithm>
#include <numeric>

namespace texgraph {
namespace {


} // namespace

std::vector<std::size_t> backToFrontOrder(std::span<const TechniqueDraw> draws, const Camera& camera) {
    const glm::mat4 view = camera.view();
    std::vector<float> depth; // view space looks down -z: the farthest has the most negative z
    for (const auto& draw : draws)
        depth.push_back((view * draw.model * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)).z);
    std::vector<std::size_t> order(draws.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return depth[a] < depth[b]; });
    return order;
}

std::vector<std::size_t> shuffledOrder(std::size_t count, std::uint32_t seed) {
    std::vector<std::size_t> order(count);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::uint32_t state = mixBits(seed + 0x9e3779b9u);
    for (std::size_t i = count; i > 1; --i) { // Fisher-Yates
        state = mixBits(state + static_cast<std::uint32_t>(i));
        std::swap(order[i - 1], order[state % i]);
    }
    return order;
}

void renderInOrder(TechniqueRenderer& renderer, const Plan& plan, const Technique& technique,
                   std::span<const TechniqueDraw> draws, std::span<const std::size_t> order,
                   const TechniqueFrame& frame, const RenderTarget& output,
                   const std::filesystem::path& baseDir) {
    TechniqueFrame next = frame;
    for (std::size_t index : order) {
        if (index >= draws.size())
            throw Error("renderInOrder: draw " + std::to_string(index) + " of " +
                        std::to_string(draws.size()));
        renderer.render(plan, technique, draws.subspan(index, 1), next, output, nullptr, baseDir);
        next.clearOutput = false;
    }
}

} // namespace texgraph
