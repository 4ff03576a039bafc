// Smallest first, each small chart tries its neighbours largest first: a big chart's plane is the one a
// sliver along its border most likely lies near, and the first that takes it keeps it.
#include "bake/chart_merging.hpp"

#include "bake/chart_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace texgraph::lightmap {
namespace {

// A chart narrower than a quarter of smallChartSide (one texel, as bake sets it) holds no texel centre
// reliably: its light is its neighbour's wherever it goes. Such a sliver merges across any crease into a
// neighbour it faces the same way as (within 87 degrees), so long as it folds over nothing: it moves on the
// surface by at most its width, less than a texel, whatever the angle.
constexpr double kSliverWidth = 0.25, kSliverCosPlane = 0.05;

class MergeTrial {
public:
    MergeTrial(const std::vector<TriangleGeometry>& triangles, const Chart& target, double area)
        : triangles_(triangles), target_(target),
          grid_(2.0 *
                std::sqrt(area / static_cast<double>(std::max<std::size_t>(target.triangles.size(), 1)))),
          tolerance_(1e-6 * std::max(target.extent().x, target.extent().y)) {
        for (std::uint32_t t : target.triangles)
            insert(t);
    }

    // Whether `t` lies within the angle of the target's plane and, projected onto its plane, overlaps none
    // of the triangles in the trial so far; if so it joins the trial.
    bool accept(std::uint32_t t, double cosNeeded) {
        if (glm::dot(triangles_[t].normal, target_.normal) < cosNeeded) return false;
        std::array<glm::dvec2, 3> corners = projected(t);
        grid_.candidates(corners.data(), nearby_);
        for (std::uint32_t local : nearby_)
            if (trianglesOverlap2d(corners.data(), projected_[local].data(), tolerance_)) return false;
        insert(t);
        return true;
    }

private:
    std::array<glm::dvec2, 3> projected(std::uint32_t t) const {
        return {target_.project(triangles_[t].p[0]), target_.project(triangles_[t].p[1]),
                target_.project(triangles_[t].p[2])};
    }
    void insert(std::uint32_t t) {
        const std::array<glm::dvec2, 3> corners = projected(t);
        grid_.insert(corners.data(), static_cast<std::uint32_t>(projected_.size()));
        projected_.push_back(corners);
    }

    const std::vector<TriangleGeometry>& triangles_;
    const Chart& target_;
    ChartGrid grid_;
    double tolerance_;
    std::vector<std::array<glm::dvec2, 3>> projected_;
    std::vector<std::uint32_t> nearby_;
};

} // namespace

void mergeSmallCharts(const MeshData& mesh, const std::vector<TriangleGeometry>& triangles,
                      const std::vector<std::vector<std::uint32_t>>& neighbours, double cosMerge,
                      double smallChartSide, std::vector<Chart>& charts) {
    std::vector<int> chartOf(triangles.size(), -1);
    std::vector<double> area(charts.size(), 0.0);
    for (std::size_t c = 0; c < charts.size(); ++c)
        for (std::uint32_t t : charts[c].triangles) {
            chartOf[t] = static_cast<int>(c);
            area[c] += triangles[t].area;
        }
    auto sliver = [&](std::size_t c) {
        return std::min(charts[c].extent().x, charts[c].extent().y) < kSliverWidth * smallChartSide;
    };
    auto small = [&](std::size_t c) { return area[c] < smallChartSide * smallChartSide || sliver(c); };
    std::vector<std::size_t> order(charts.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return area[a] < area[b]; });
    std::vector<std::size_t> targets;
    for (std::size_t c : order) {
        if (charts[c].triangles.empty() || !small(c)) continue;
        targets.clear();
        for (std::uint32_t t : charts[c].triangles)
            for (std::uint32_t n : neighbours[t])
                if (chartOf[n] >= 0 && static_cast<std::size_t>(chartOf[n]) != c)
                    targets.push_back(static_cast<std::size_t>(chartOf[n]));
        std::sort(targets.begin(), targets.end(), [&](std::size_t a, std::size_t b) {
            return area[a] > area[b] || (area[a] == area[b] && a < b);
        });
        targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
        for (std::size_t target : targets) {
            MergeTrial trial(triangles, charts[target], area[target]);
            const double cosNeeded = sliver(c) ? kSliverCosPlane : cosMerge;
            const bool fits = std::all_of(charts[c].triangles.begin(), charts[c].triangles.end(),
                                          [&](std::uint32_t t) { return trial.accept(t, cosNeeded); });
            if (!fits) continue;
            for (std::uint32_t t : charts[c].triangles) {
                chartOf[t] = static_cast<int>(target);
                charts[target].triangles.push_back(t);
            }
            area[target] += area[c];
            area[c] = 0.0;
            charts[c].triangles.clear();
            fitChartRectangle(charts[target], mesh);
            break;
        }
    }
    std::erase_if(charts, [](const Chart& chart) { return chart.triangles.empty(); });
}

} // namespace texgraph::lightmap
