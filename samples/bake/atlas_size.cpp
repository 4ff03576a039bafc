#include "atlas_size.hpp"

#include "texgraph/error.hpp"
#include "texgraph/lightmap_chart.hpp"
#include "texgraph/lightmap_pack.hpp"

namespace texbake {

namespace lm = texgraph::lightmap;

int chosenAtlasSize(const lm::Scene& scene, const lm::BakeOptions& options) {
    // Charting is cheap next to the bake (the room: 10 ms), so the charts are made once here and packed at
    // each size in turn; the bake makes them again, the same.
    std::vector<lm::MeshCharts> charts;
    for (std::size_t m = 0; m < scene.meshes.size(); ++m)
        charts.push_back(lm::buildCharts(scene.meshes[m].geometry, static_cast<int>(m), options.charting));
    for (int size = kSmallestChosenAtlas; size < kLargestChosenAtlas; size *= 2) {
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
