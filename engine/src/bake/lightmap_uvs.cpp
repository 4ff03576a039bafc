// Light-map coordinates per vertex. A vertex shared by triangles of two charts sits at two places in the
// atlas, so it is split: one copy per (chart, input vertex).
#include "texgraph/lightmap_bake.hpp"

#include <unordered_map>

namespace texgraph::lightmap {

BakedMesh assignLightmapUvs(const MeshData& mesh, int meshIndex, const PackedCharts& packed, int atlasSize) {
    const std::size_t triangles = mesh.indices.size() / 3;
    std::vector<int> chartOf(triangles, -1);
    for (std::size_t c = 0; c < packed.charts.size(); ++c)
        if (packed.charts[c].mesh == meshIndex)
            for (std::uint32_t t : packed.charts[c].triangles)
                chartOf[t] = static_cast<int>(c);

    BakedMesh baked;
    baked.atlas = meshIndex < static_cast<int>(packed.meshAtlas.size()) ? packed.meshAtlas[meshIndex] : -1;
    std::unordered_map<std::uint64_t, std::uint32_t> copies;
    baked.geometry.indices.reserve(triangles * 3);
    for (std::size_t t = 0; t < triangles; ++t) {
        const int chart = chartOf[t];
        for (int corner = 0; corner < 3; ++corner) {
            const std::uint32_t source = mesh.indices[3 * t + corner];
            const std::uint64_t key = (static_cast<std::uint64_t>(chart + 1) << 32) | source;
            auto [found, inserted] =
                copies.try_emplace(key, static_cast<std::uint32_t>(baked.sourceVertex.size()));
            if (inserted) {
                Vertex vertex = mesh.vertices[source];
                // Skipped (zero-area) triangles cover nothing when drawn; their corners get (0, 0).
                vertex.uv1 = glm::vec2(0.0f);
                if (chart >= 0) {
                    const Chart& owner = packed.charts[static_cast<std::size_t>(chart)];
                    const glm::dvec2 atlas =
                        packed.placements[static_cast<std::size_t>(chart)].atlasFromPlane(
                            owner.project(glm::dvec3(vertex.position)));
                    vertex.uv1 = glm::vec2(atlas / static_cast<double>(atlasSize));
                }
                baked.geometry.vertices.push_back(vertex);
                baked.sourceVertex.push_back(source);
            }
            baked.geometry.indices.push_back(found->second);
        }
    }
    return baked;
}

} // namespace texgraph::lightmap
