#include "bake_summary.hpp"

#include "chart_report.hpp"

namespace texbake {

namespace lm = texgraph::lightmap;

void printSummary(std::ostream& out, const std::string& stem, const lm::Scene& scene,
                  const lm::BakeOptions& options, const lm::BakeResult& result) {
    const auto& stats = result.stats;
    const AtlasUse use = atlasUse(result);
    auto percent = [](double fraction) { return static_cast<int>(100.0 * fraction + 0.5); };
    out << "texgraph-bake: " << stem << ": " << scene.meshes.size() << " meshes, "
        << result.packed.charts.size() << " charts (" << result.packed.splitCount << " split) in "
        << result.packed.atlasCount << " " << options.packing.atlasSize << "x" << options.packing.atlasSize
        << " atlas(es), " << percent(use.rectangles) << "% used (" << percent(use.footprints)
        << "% in the charts' bilinear footprints, " << percent(use.triangles) << "% under triangles) at "
        << options.packing.texelsPerUnit << " texels per unit\n"
        << "texgraph-bake: " << stats.coveredTexels << " texels baked (" << stats.fallbackTexels
        << " at sliver centroids), " << stats.dilatedTexels << " dilated, " << stats.skippedTriangles
        << " degenerate triangles skipped; " << stats.shadowRays << " shadow rays, " << stats.occlusionRays
        << " occlusion rays\n";
    if (stats.pathRays > 0)
        out << "texgraph-bake: indirect light: " << options.samples << " samples per texel, up to "
            << options.bounces << (options.bounces == 1 ? " bounce" : " bounces") << ", "
            << stats.emissiveTriangles << " emissive triangles, " << stats.pathRays
            << " path rays; noise (standard error over the mean) " << 100.0 * stats.noise << " %\n";
    else
        out << "texgraph-bake: indirect light: none (no sky, no emissive surface, nothing that reflects)\n";
    out << "texgraph-bake: charting " << stats.chartingSeconds << " s, baking " << stats.bakingSeconds
        << " s, dilation " << stats.dilationSeconds << " s\n"
        << "texgraph-bake: " << chartReport(chartStretch(scene, result.packed), options.packing.texelsPerUnit)
        << "\n";
}

} // namespace texbake
