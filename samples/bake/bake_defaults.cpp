#include "bake_defaults.hpp"

#include "texgraph/error.hpp"
#include "texgraph/lightmap_chart.hpp"
#include "texgraph/lightmap_pack.hpp"

#include <cmath>

namespace texbake {

namespace lm = texgraph::lightmap;

double chosenTexelsPerUnit(const lm::Scene& scene) {
    const double area = lm::surfaceArea(scene);
    if (!(area > 0.0) || !std::isfinite(area)) return 16.0;
    // Three significant digits: a density the user can read back and pass on the command line.
    const double exact = std::sqrt(kTexelBudget / area);
    const double step = std::pow(10.0, std::floor(std::log10(exact)) - 2.0);
    return std::round(exact / step) * step;
}

int chosenAtlasSize(const lm::Scene& scene, const lm::BakeOptions& options) {
    // Charting is cheap next to the bake (the room: 10 ms), so the charts are made once here and packed at
    // each size in turn; the bake makes them again, the same.
    const lm::ChartingOptions charting = lm::bakeChartingOptions(options);
    std::vector<lm::MeshCharts> charts;
    double rectArea = 0.0;
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        charts.push_back(lm::buildCharts(scene.meshes[m].geometry, static_cast<int>(m), charting));
        for (const lm::Chart& chart : charts.back().charts) {
            const glm::ivec2 size = lm::chartRectSize(chart, options.packing);
            rectArea += static_cast<double>(size.x) * size.y;
        }
    }
    // No atlas smaller than the rectangles' total area holds them.
    const int first =
        std::max(kAtlasStep, static_cast<int>(std::ceil(std::sqrt(rectArea) / kAtlasStep)) * kAtlasStep);
    for (int size = first; size < kLargestChosenAtlas; size += kAtlasStep) {
        lm::PackOptions packing = options.packing;
        packing.atlasSize = size;
        try {
            const lm::PackedCharts packed = lm::packCharts(scene.meshes, charts, packing);
            if (packed.atlasCount <= 1 && packed.splitCount == 0) return size;
        } catch (const texgraph::Error&) { // a mesh or triangle too large for this size: try the next
        }
    }
    return kLargestChosenAtlas;
}

} // namespace texbake
