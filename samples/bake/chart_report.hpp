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
};

ChartStretch chartStretch(const texgraph::lightmap::Scene& scene,
                          const texgraph::lightmap::PackedCharts& packed);

// "10 charts; stretch: smallest singular value 1 (area-weighted mean 1); 16 texels per unit in the charts'
// planes, at least 16 on the surface".
std::string chartReport(const ChartStretch& stretch, double texelsPerUnit);

} // namespace texbake
