#include "bake/chart_grid.hpp"

#include <algorithm>
#include <cmath>

namespace texgraph::lightmap {

ChartGrid::CellRange ChartGrid::cells(const glm::dvec2 corners[3]) const {
    const glm::dvec2 lo = glm::min(corners[0], glm::min(corners[1], corners[2]));
    const glm::dvec2 hi = glm::max(corners[0], glm::max(corners[1], corners[2]));
    return {static_cast<std::int64_t>(std::floor(lo.x / cellSize_)),
            static_cast<std::int64_t>(std::floor(lo.y / cellSize_)),
            static_cast<std::int64_t>(std::floor(hi.x / cellSize_)),
            static_cast<std::int64_t>(std::floor(hi.y / cellSize_))};
}

void ChartGrid::insert(const glm::dvec2 corners[3], std::uint32_t id) {
    const CellRange range = cells(corners);
    for (std::int64_t y = range.y0; y <= range.y1; ++y)
        for (std::int64_t x = range.x0; x <= range.x1; ++x)
            cells_[key(x, y)].push_back(id);
}

void ChartGrid::candidates(const glm::dvec2 corners[3], std::vector<std::uint32_t>& out) const {
    out.clear();
    const CellRange range = cells(corners);
    for (std::int64_t y = range.y0; y <= range.y1; ++y)
        for (std::int64_t x = range.x0; x <= range.x1; ++x)
            if (const auto found = cells_.find(key(x, y)); found != cells_.end())
                out.insert(out.end(), found->second.begin(), found->second.end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
}

} // namespace texgraph::lightmap
