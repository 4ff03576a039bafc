#include "undersampled_charts.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace texbake {

namespace lm = texgraph::lightmap;

std::vector<std::string> undersampledChartWarnings(const lm::Scene& scene, const lm::BakeResult& result,
                                                   double texelsPerUnit) {
    // Covered texels per chart, from the atlases' owners.
    std::vector<std::size_t> covered(result.packed.charts.size(), 0);
    for (const lm::Atlas& atlas : result.atlases)
        for (std::size_t texel = 0; texel < atlas.owner.size(); ++texel)
            if (atlas.kind[texel] == lm::TexelKind::Covered && atlas.owner[texel] >= 0)
                ++covered[static_cast<std::size_t>(atlas.owner[texel])];
    struct MeshTally {
        std::size_t charts = 0, undersampled = 0;
        double thinnest = 0.0; // the smallest extent of an undersampled chart, world units
    };
    std::vector<MeshTally> meshes(scene.meshes.size());
    const std::size_t useful = static_cast<std::size_t>(kUsefulChartTexels * kUsefulChartTexels);
    for (std::size_t c = 0; c < result.packed.charts.size(); ++c) {
        const lm::Chart& chart = result.packed.charts[c];
        MeshTally& tally = meshes.at(static_cast<std::size_t>(chart.mesh));
        ++tally.charts;
        if (covered[c] >= useful) continue;
        const double across = std::min(chart.extent().x, chart.extent().y);
        tally.thinnest = tally.undersampled == 0 ? across : std::min(tally.thinnest, across);
        ++tally.undersampled;
    }
    std::vector<std::string> lines;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const MeshTally& tally = meshes[m];
        if (tally.undersampled == 0) continue;
        std::ostringstream line;
        line << scene.meshes[m].name << ": " << tally.undersampled << " of " << tally.charts
             << " charts get fewer than " << kUsefulChartTexels << " x " << kUsefulChartTexels
             << " texels (the thinnest is " << tally.thinnest << " units across); ";
        // A chart spans its extent times the density in texels along each axis.
        if (tally.thinnest > 0.0) {
            const double needed = std::ceil(kUsefulChartTexels / tally.thinnest);
            line << "--texels-per-unit " << needed << " would give each " << kUsefulChartTexels << " x "
                 << kUsefulChartTexels;
            if (needed > 64.0 * texelsPerUnit)
                line << ", more than 64 times the density baked at: such slivers need merging into their "
                        "neighbours, not more texels";
        } else {
            line << "its charts have no width: no texel density gives them texels";
        }
        lines.push_back(line.str());
    }
    return lines;
}

} // namespace texbake
