// Shelf packing: rectangles sorted tallest first are laid left to right in rows ("shelves"); a rectangle
// that does not fit in the row starts the next one. One mesh's charts share an atlas, so a mesh is placed
// as a whole: if its charts do not all fit in what is left of the current atlas, it starts a new one.
#include "texgraph/error.hpp"
#include "texgraph/lightmap_pack.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>

namespace texgraph::lightmap {
namespace {

std::string number(double value) {
    std::ostringstream text;
    text << value;
    return text.str();
}

void checkOptions(const PackOptions& options) {
    if (!(options.texelsPerUnit > 0.0 && std::isfinite(options.texelsPerUnit)))
        throw Error("texels per unit must be a positive number, got " + number(options.texelsPerUnit));
    if (options.atlasSize < 8 || options.atlasSize > 16384)
        throw Error("atlas size must be in [8, 16384] texels, got " + std::to_string(options.atlasSize));
    if (options.padding < 0 || options.padding > 64)
        throw Error("padding must be in [0, 64] texels, got " + std::to_string(options.padding));
}

std::string sizeText(glm::ivec2 size) {
    return std::to_string(size.x) + " x " + std::to_string(size.y);
}

struct Shelves {
    int atlas = 0;
    int x = 0, y = 0, rowHeight = 0;

    bool place(glm::ivec2 size, int atlasSize, glm::ivec2& at) {
        if (x + size.x > atlasSize) { // next row
            y += rowHeight;
            x = 0;
            rowHeight = 0;
        }
        if (x + size.x > atlasSize || y + size.y > atlasSize) return false;
        at = {x, y};
        x += size.x;
        rowHeight = std::max(rowHeight, size.y);
        return true;
    }
};

// Splits every chart of one mesh that is larger than an atlas until each piece fits.
std::vector<Chart> fittingCharts(const SceneMesh& mesh, std::vector<Chart> charts, const PackOptions& options,
                                 int& splitCount) {
    std::vector<Chart> fitting;
    while (!charts.empty()) {
        Chart chart = std::move(charts.back());
        charts.pop_back();
        const glm::ivec2 size = chartRectSize(chart, options);
        if (size.x <= options.atlasSize && size.y <= options.atlasSize) {
            fitting.push_back(std::move(chart));
            continue;
        }
        Chart first, second;
        if (!splitChart(chart, mesh.geometry, first, second))
            throw Error(mesh.name + ": triangle " + std::to_string(chart.triangles.front()) + " needs " +
                        sizeText(size) + " light-map texels at " + number(options.texelsPerUnit) +
                        " texels per unit, more than the " + std::to_string(options.atlasSize) + " x " +
                        std::to_string(options.atlasSize) +
                        " atlas holds (use fewer texels per unit or a larger atlas)");
        ++splitCount;
        charts.push_back(std::move(second));
        charts.push_back(std::move(first));
    }
    return fitting;
}

} // namespace

glm::ivec2 chartRectSize(const Chart& chart, const PackOptions& options) {
    // The bilinear footprint of the chart's triangles: texels whose centre lies within one texel of them
    // (see ChartPlacement), so w texels of chart need ceil(w + 1.5); then the padding. Clamped so that an
    // absurd scale is "too large", not an overflow.
    auto texels = [&](double extent) {
        const double needed = std::ceil(extent * options.texelsPerUnit + 1.5) + options.padding;
        return static_cast<int>(std::min(needed, 1e9));
    };
    return {texels(chart.extent().x), texels(chart.extent().y)};
}

PackedCharts packCharts(std::span<const SceneMesh> meshes, std::vector<MeshCharts> charts,
                        const PackOptions& options) {
    checkOptions(options);
    PackedCharts packed;
    packed.meshAtlas.assign(meshes.size(), -1);
    Shelves shelves;
    bool atlasStarted = false;
    double rectArea = 0.0;
    for (std::size_t m = 0; m < meshes.size() && m < charts.size(); ++m) {
        std::vector<Chart> meshCharts =
            fittingCharts(meshes[m], std::move(charts[m].charts), options, packed.splitCount);
        if (meshCharts.empty()) continue;
        std::vector<glm::ivec2> sizes;
        for (const Chart& chart : meshCharts)
            sizes.push_back(chartRectSize(chart, options));
        std::vector<std::size_t> order(meshCharts.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            return sizes[a].y > sizes[b].y || (sizes[a].y == sizes[b].y && sizes[a].x > sizes[b].x);
        });

        auto placeAll = [&](Shelves& trial, std::vector<glm::ivec2>& at) {
            at.assign(meshCharts.size(), glm::ivec2(0));
            for (std::size_t i : order)
                if (!trial.place(sizes[i], options.atlasSize, at[i])) return false;
            return true;
        };
        std::vector<glm::ivec2> at;
        Shelves trial = shelves;
        if (!atlasStarted || !placeAll(trial, at)) {
            trial = Shelves{.atlas = atlasStarted ? shelves.atlas + 1 : 0};
            if (!placeAll(trial, at))
                throw Error(meshes[m].name + ": its " + std::to_string(meshCharts.size()) +
                            " charts do not fit in one " + std::to_string(options.atlasSize) + " x " +
                            std::to_string(options.atlasSize) + " atlas at " + number(options.texelsPerUnit) +
                            " texels per unit (use fewer texels per unit or a larger atlas)");
        }
        shelves = trial;
        atlasStarted = true;
        packed.meshAtlas[m] = shelves.atlas;
        for (std::size_t i = 0; i < meshCharts.size(); ++i) {
            ChartPlacement placement;
            placement.atlas = shelves.atlas;
            placement.rectMin = at[i];
            placement.rectSize = sizes[i];
            // Half the padding before the footprint, then one texel of footprint before the chart's edge.
            placement.corner = glm::dvec2(at[i]) + glm::dvec2(options.padding / 2 + 1.0);
            placement.anchor = {meshCharts[i].min.x, meshCharts[i].max.y};
            placement.texelsPerUnit = options.texelsPerUnit;
            rectArea += static_cast<double>(sizes[i].x) * sizes[i].y;
            packed.charts.push_back(std::move(meshCharts[i]));
            packed.placements.push_back(placement);
        }
    }
    packed.atlasCount = atlasStarted ? shelves.atlas + 1 : 0;
    if (packed.atlasCount > 0)
        packed.coverage =
            rectArea / (static_cast<double>(packed.atlasCount) * options.atlasSize * options.atlasSize);
    return packed;
}

} // namespace texgraph::lightmap
