// A uniform grid of projected triangles, so that checking a new triangle of a growing chart for overlap
// looks at its neighbours in the plane rather than at every triangle of the chart.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <unordered_map>
#include <vector>

namespace texgraph::lightmap {

class ChartGrid {
public:
    explicit ChartGrid(double cellSize) : cellSize_(cellSize) {}

    void insert(const glm::dvec2 corners[3], std::uint32_t id);
    // Every id whose cells meet the triangle's bounding box (possibly more than once).
    void candidates(const glm::dvec2 corners[3], std::vector<std::uint32_t>& out) const;

private:
    struct CellRange {
        std::int64_t x0, y0, x1, y1;
    };
    CellRange cells(const glm::dvec2 corners[3]) const;
    static std::uint64_t key(std::int64_t x, std::int64_t y) {
        return (static_cast<std::uint64_t>(x) << 32) ^ static_cast<std::uint64_t>(y & 0xffffffff);
    }

    double cellSize_;
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

} // namespace texgraph::lightmap
