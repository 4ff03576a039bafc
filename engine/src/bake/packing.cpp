// Skyline packing, bottom-left: the atlas keeps the profile of its upper edge (segments of x, width and the
// height filled below them); each rectangle, largest first, goes where its top would be lowest, upright or
// turned by 90 degrees. One mesh's charts share an atlas, so a mesh is placed as a whole: if its charts do
// not all fit in what is left of the current atlas, it starts a new one.
#include "texgraph/error.hpp"
#include "texgraph/lightmap_pack.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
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

struct Skyline {
    struct Segment {
        int x, width, height;
    };
    int atlas = 0;
    std::vector<Segment> segments;

    explicit Skyline(int atlasSize, int atlasNumber = 0) : atlas(atlasNumber), segments{{0, atlasSize, 0}} {}

    // The lowest y at which a rectangle `width` wide can sit with its left edge at segment i, or -1.
    int heightAt(std::size_t i, int width, int atlasSize) const {
        const int x = segments[i].x;
        if (x + width > atlasSize) return -1;
        int y = 0;
        for (std::size_t j = i; j < segments.size() && segments[j].x < x + width; ++j)
            y = std::max(y, segments[j].height);
        return y;
    }

    struct Spot {
        glm::ivec2 at{0};
        bool turned = false;
        bool found = false;
    };
    // Bottom-left: the lowest top, then the leftmost; upright before turned on a tie, so square and
    // already well-fitting rectangles keep their orientation.
    Spot find(glm::ivec2 size, int atlasSize) const {
        Spot best;
        int bestTop = 0;
        for (const bool turned : {false, true}) {
            const glm::ivec2 s = turned ? glm::ivec2(size.y, size.x) : size;
            for (std::size_t i = 0; i < segments.size(); ++i) {
                const int y = heightAt(i, s.x, atlasSize);
                if (y < 0 || y + s.y > atlasSize) continue;
                if (!best.found || y + s.y < bestTop || (y + s.y == bestTop && segments[i].x < best.at.x)) {
                    best = {{segments[i].x, y}, turned, true};
                    bestTop = y + s.y;
                }
            }
        }
        return best;
    }

    // The rectangle at `at` raises the profile over its width to its top; the space below it is lost.
    void add(glm::ivec2 at, glm::ivec2 size) {
        const int right = at.x + size.x;
        const Segment raised{at.x, size.x, at.y + size.y};
        std::vector<Segment> next;
        bool inserted = false;
        for (const Segment& segment : segments) {
            const int end = segment.x + segment.width;
            if (end <= at.x || segment.x >= right) {
                if (!inserted && segment.x >= right) {
                    next.push_back(raised);
                    inserted = true;
                }
                next.push_back(segment);
                continue;
            }
            if (segment.x < at.x) next.push_back({segment.x, at.x - segment.x, segment.height});
            if (!inserted) {
                next.push_back(raised);
                inserted = true;
            }
            if (end > right) next.push_back({right, end - right, segment.height});
        }
        if (!inserted) next.push_back(raised);
        // Neighbours at one height are one segment: fewer places to try, the same profile.
        segments.clear();
        for (const Segment& segment : next)
            if (!segments.empty() && segments.back().height == segment.height)
                segments.back().width += segment.width;
            else
                segments.push_back(segment);
    }
};

// Turns a chart by 90 degrees in its plane: (u, v) becomes (v, -u), still right-handed about the normal.
void turnChart(Chart& chart) {
    const glm::dvec3 oldU = chart.axisU;
    chart.axisU = chart.axisV;
    chart.axisV = -oldU;
    const glm::dvec2 lo = chart.min, hi = chart.max;
    chart.min = {lo.y, -hi.x};
    chart.max = {hi.y, -lo.x};
}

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

namespace {

int topOf(const Skyline& skyline) {
    int top = 0;
    for (const auto& segment : skyline.segments)
        top = std::max(top, segment.height);
    return top;
}

// Places a group of rectangles on `skyline` in several orders (longest side, height, area and width
// first: each wins on some mix of shapes) and keeps the order whose profile ends lowest. False when no
// order fits them all; `skyline` is then unchanged.
bool placeGroup(Skyline& skyline, const std::vector<glm::ivec2>& sizes, int atlasSize,
                std::vector<Skyline::Spot>& spots) {
    using Key = long long;
    const std::array<std::function<Key(glm::ivec2)>, 4> keys{
        [](glm::ivec2 s) { return Key(std::max(s.x, s.y)) << 32 | Key(s.x) * s.y; },
        [](glm::ivec2 s) { return Key(std::min(s.x, s.y)) << 32 | Key(std::max(s.x, s.y)); },
        [](glm::ivec2 s) { return Key(s.x) * s.y; },
        [](glm::ivec2 s) { return Key(s.x + s.y); },
    };
    bool placed = false;
    int bestTop = 0;
    std::vector<Skyline::Spot> trialSpots;
    std::vector<std::size_t> order(sizes.size());
    for (const auto& key : keys) {
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return key(sizes[a]) > key(sizes[b]); });
        Skyline trial = skyline;
        trialSpots.assign(sizes.size(), {});
        bool fits = true;
        for (std::size_t i : order) {
            trialSpots[i] = trial.find(sizes[i], atlasSize);
            if (!trialSpots[i].found) {
                fits = false;
                break;
            }
            trial.add(trialSpots[i].at, trialSpots[i].turned ? glm::ivec2(sizes[i].y, sizes[i].x) : sizes[i]);
        }
        if (!fits || (placed && topOf(trial) >= bestTop)) continue;
        placed = true;
        bestTop = topOf(trial);
        spots = trialSpots;
        skyline = std::move(trial);
    }
    return placed;
}

} // namespace

PackedCharts packCharts(std::span<const SceneMesh> meshes, std::vector<MeshCharts> charts,
                        const PackOptions& options) {
    checkOptions(options);
    PackedCharts packed;
    packed.meshAtlas.assign(meshes.size(), -1);
    // Every mesh's charts (split to fit an atlas) with their rectangles.
    std::vector<std::vector<Chart>> meshCharts(meshes.size());
    std::vector<std::vector<glm::ivec2>> meshSizes(meshes.size());
    std::vector<glm::ivec2> allSizes;
    for (std::size_t m = 0; m < meshes.size() && m < charts.size(); ++m) {
        meshCharts[m] = fittingCharts(meshes[m], std::move(charts[m].charts), options, packed.splitCount);
        for (const Chart& chart : meshCharts[m])
            meshSizes[m].push_back(chartRectSize(chart, options));
        allSizes.insert(allSizes.end(), meshSizes[m].begin(), meshSizes[m].end());
    }
    // Where each chart goes, mesh by mesh; all in one atlas when they fit there together (the usual case,
    // and the tightest: every mesh's pieces fill the others' gaps), else mesh after mesh, a new atlas when
    // a mesh does not fit in what is left of the current one.
    std::vector<std::vector<Skyline::Spot>> meshSpots(meshes.size());
    std::vector<int> atlasOf(meshes.size(), -1);
    int atlasCount = 0;
    std::vector<Skyline::Spot> spots;
    Skyline together(options.atlasSize);
    if (!allSizes.empty() && placeGroup(together, allSizes, options.atlasSize, spots)) {
        atlasCount = 1;
        std::size_t next = 0;
        for (std::size_t m = 0; m < meshes.size(); ++m) {
            if (meshSizes[m].empty()) continue;
            atlasOf[m] = 0;
            meshSpots[m].assign(spots.begin() + static_cast<std::ptrdiff_t>(next),
                                spots.begin() + static_cast<std::ptrdiff_t>(next + meshSizes[m].size()));
            next += meshSizes[m].size();
        }
    } else {
        Skyline skyline(options.atlasSize);
        for (std::size_t m = 0; m < meshes.size(); ++m) {
            if (meshSizes[m].empty()) continue;
            if (atlasCount == 0 || !placeGroup(skyline, meshSizes[m], options.atlasSize, meshSpots[m])) {
                skyline = Skyline(options.atlasSize, atlasCount);
                if (!placeGroup(skyline, meshSizes[m], options.atlasSize, meshSpots[m]))
                    throw Error(meshes[m].name + ": its " + std::to_string(meshSizes[m].size()) +
                                " charts do not fit in one " + std::to_string(options.atlasSize) + " x " +
                                std::to_string(options.atlasSize) + " atlas at " +
                                number(options.texelsPerUnit) +
                                " texels per unit (use fewer texels per unit or a larger atlas)");
                ++atlasCount;
            }
            atlasOf[m] = skyline.atlas;
        }
    }

    double rectArea = 0.0;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        packed.meshAtlas[m] = atlasOf[m];
        for (std::size_t i = 0; i < meshCharts[m].size(); ++i) {
            Chart& chart = meshCharts[m][i];
            const Skyline::Spot& spot = meshSpots[m][i];
            glm::ivec2 size = meshSizes[m][i];
            if (spot.turned) {
                turnChart(chart);
                size = {size.y, size.x};
            }
            ChartPlacement placement;
            placement.atlas = atlasOf[m];
            placement.rectMin = spot.at;
            placement.rectSize = size;
            // Half the padding before the footprint, then one texel of footprint before the chart's edge.
            placement.corner = glm::dvec2(spot.at) + glm::dvec2(options.padding / 2 + 1.0);
            placement.anchor = {chart.min.x, chart.max.y};
            placement.texelsPerUnit = options.texelsPerUnit;
            placement.turned = spot.turned;
            rectArea += static_cast<double>(size.x) * size.y;
            packed.charts.push_back(std::move(chart));
            packed.placements.push_back(placement);
        }
    }
    packed.atlasCount = atlasCount;
    if (packed.atlasCount > 0)
        packed.coverage =
            rectArea / (static_cast<double>(packed.atlasCount) * options.atlasSize * options.atlasSize);
    return packed;
}

} // namespace texgraph::lightmap
