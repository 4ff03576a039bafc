// What a bake's charts are like, as a baker's user compares them: how many, how much each triangle is
// stretched by its chart's projection (the singular values of the map from the triangle to the chart's
// plane: 1 and 1 for a triangle in the plane, 1 and cos(tilt) for one tilted towards it), and the texel
// density that gives on the surface.
#pragma once

#include "texgraph/lightmap_bake.hpp"
#include "texgraph/lightmap_scene.hpp"

#include <string>

namespace texbake {

struct ChartStretch {
    std::size_t charts = 0;
    double smallest = 1.0;     // the smallest singular value of any triangle's map
    double areaWeighted = 1.0; // the smaller singular value, averaged over the charted area
    // The smaller singular value that 99 % of the charted area is at or above: slivers merged across
    // creases (lightmap_chart.hpp) can be stretched far more than the rest, on next to no area.
    double percentile1 = 1.0;
};

ChartStretch chartStretch(const texgraph::lightmap::Scene& scene,
                          const texgraph::lightmap::PackedCharts& packed);

// "10 charts; stretch: smallest singular value 1 (99 % of the area at least 1, area-weighted mean 1); 16
// texels per unit in the charts' planes, at least 16 on 99 % of the surface".
std::string chartReport(const ChartStretch& stretch, double texelsPerUnit);

// How much of the atlases the charts use, three ways: their packed rectangles (what the packer fills), the
// texels a bilinear lookup inside a chart reads (its footprint: covered texels and the first dilated
// ring; xatlas's "utilization" counts the same, plus padding) and the texels whose centre lies on a
// triangle (the light the bake computes).
struct AtlasUse {
    double rectangles = 0.0, footprints = 0.0, triangles = 0.0;
};
AtlasUse atlasUse(const texgraph::lightmap::BakeResult& result);

} // namespace texbake
