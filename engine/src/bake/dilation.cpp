#include "bake/dilation.hpp"

#include <glm/glm.hpp>
#include <utility>

namespace texgraph::lightmap {
namespace {

std::size_t dilateChart(int chart, const ChartPlacement& rect, Atlas& atlas) {
    const int size = atlas.size();
    auto texelIndex = [size](int x, int y) { return static_cast<std::size_t>(y) * size + x; };
    std::vector<std::pair<int, int>> frontier;
    for (int y = rect.rectMin.y; y < rect.rectMin.y + rect.rectSize.y; ++y)
        for (int x = rect.rectMin.x; x < rect.rectMin.x + rect.rectSize.x; ++x)
            if (atlas.owner[texelIndex(x, y)] == chart) frontier.emplace_back(x, y);

    std::vector<char> queued(static_cast<std::size_t>(rect.rectSize.x) * rect.rectSize.y, 0);
    auto queuedAt = [&](int x, int y) -> char& {
        return queued[static_cast<std::size_t>(y - rect.rectMin.y) * rect.rectSize.x + (x - rect.rectMin.x)];
    };
    std::size_t filled = 0;
    for (int ring = 1; !frontier.empty(); ++ring) {
        std::vector<std::pair<int, int>> next;
        for (const auto& [fx, fy] : frontier)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int x = fx + dx, y = fy + dy;
                    if (!rect.ownsTexel(x, y) || atlas.owner[texelIndex(x, y)] >= 0 || queuedAt(x, y))
                        continue;
                    queuedAt(x, y) = 1;
                    next.emplace_back(x, y);
                }
        // Values first, then ownership: a ring reads only the rings before it, whatever the visiting order.
        std::vector<glm::dvec3> values(next.size(), glm::dvec3(0.0));
        for (std::size_t i = 0; i < next.size(); ++i) {
            const auto [x, y] = next[i];
            int count = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (!rect.ownsTexel(nx, ny) || atlas.owner[texelIndex(nx, ny)] != chart) continue;
                    for (int c = 0; c < 3; ++c)
                        values[i][c] += atlas.irradiance.at(nx, ny, c);
                    ++count;
                }
            if (count > 0) values[i] /= static_cast<double>(count);
        }
        for (std::size_t i = 0; i < next.size(); ++i) {
            const auto [x, y] = next[i];
            const std::size_t texel = texelIndex(x, y);
            atlas.owner[texel] = chart;
            atlas.kind[texel] = TexelKind::Dilated;
            atlas.dilationRing[texel] = ring;
            for (int c = 0; c < 3; ++c)
                atlas.irradiance.at(x, y, c) = static_cast<float>(values[i][c]);
        }
        filled += next.size();
        frontier = std::move(next);
    }
    return filled;
}

} // namespace

std::size_t dilateCharts(const PackedCharts& packed, std::vector<Atlas>& atlases) {
    std::size_t filled = 0;
    for (std::size_t c = 0; c < packed.charts.size(); ++c) {
        const ChartPlacement& placement = packed.placements[c];
        filled +=
            dilateChart(static_cast<int>(c), placement, atlases[static_cast<std::size_t>(placement.atlas)]);
    }
    return filled;
}

} // namespace texgraph::lightmap
