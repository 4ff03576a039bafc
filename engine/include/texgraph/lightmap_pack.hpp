// Combining the charts into light-map atlases (the lecture's "combine sections of the chosen planes into
// larger maps"): each chart becomes a rectangle of texels, scaled by texels per world unit, and rectangles
// are packed into square atlases, each turned by 90 degrees where that fits better. A chart owns every
// texel of its rectangle: the texels its triangles cover, a one-texel ring that bilinear lookups inside the chart reach, and half the padding on
// each side, so that rectangles of neighbouring charts are `padding` texels apart beyond those rings.
#pragma once

#include "texgraph/lightmap_chart.hpp"
#include "texgraph/lightmap_scene.hpp"

#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace texgraph::lightmap {

struct PackOptions {
    double texelsPerUnit = 16.0; // light-map texels per world unit, along each axis of a chart
    int atlasSize = 512;         // width and height of every atlas, in texels
    int padding = 2;             // texels between the bilinear footprints of two charts
};

// Where a chart sits: an atlas position (in texels: texel (i, j) spans [i, i+1) x [j, j+1), its centre at
// i + 0.5) is tied to plane coordinates by atlas = corner + texelsPerUnit * (p.x - anchor.x, anchor.y - p.y),
// with anchor = (chart.min.x, chart.max.y): image rows run down the chart's v axis, so a preview shows each
// chart as it looks from its front.
struct ChartPlacement {
    int atlas = 0;
    glm::ivec2 rectMin{0};
    glm::ivec2 rectSize{0};
    glm::dvec2 corner{0.0};
    glm::dvec2 anchor{0.0};
    double texelsPerUnit = 1.0;
    bool turned = false; // packCharts turned the chart (its axes) by 90 degrees to fit it better

    glm::dvec2 atlasFromPlane(const glm::dvec2& p) const {
        return corner + texelsPerUnit * glm::dvec2(p.x - anchor.x, anchor.y - p.y);
    }
    glm::dvec2 planeFromAtlas(const glm::dvec2& a) const {
        return {anchor.x + (a.x - corner.x) / texelsPerUnit, anchor.y - (a.y - corner.y) / texelsPerUnit};
    }
    bool ownsTexel(int x, int y) const {
        return x >= rectMin.x && y >= rectMin.y && x < rectMin.x + rectSize.x && y < rectMin.y + rectSize.y;
    }
};

struct PackedCharts {
    std::vector<Chart> charts;              // every mesh's charts, after splits; Chart::mesh says whose
    std::vector<ChartPlacement> placements; // one per chart
    std::vector<int> meshAtlas;             // the atlas of each mesh's charts; -1 for a mesh with none
    int atlasCount = 0;
    int splitCount = 0;  // charts split because they were larger than an atlas
    double coverage = 0; // the fraction of the atlases' texels inside some chart's rectangle
};

// The rectangle size a chart needs, in texels.
glm::ivec2 chartRectSize(const Chart& chart, const PackOptions& options);

// Packs the charts of all meshes (`charts[m]` are mesh m's); a chart placed turned has its axes turned
// (Chart::axisU becomes axisV, axisV becomes -axisU), so ChartPlacement's mapping is unchanged. A chart whose rectangle is larger than an atlas
// is split (splitChart) until every piece fits; one triangle too large for an atlas is an error naming the
// mesh and the triangle. All of a mesh's charts go to one atlas, a new one when the current is full; a mesh
// whose charts do not fit in an empty atlas is an error naming it. Throws texgraph::Error for bad options.
PackedCharts packCharts(std::span<const SceneMesh> meshes, std::vector<MeshCharts> charts,
                        const PackOptions& options);

} // namespace texgraph::lightmap
