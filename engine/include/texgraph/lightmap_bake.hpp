// Generating the map (the lecture's "Generating the Map"): every texel centre inside a chart's triangles is
// mapped back to world space through the inverse of the chart's projection and receives the illumination
// there: direct diffuse irradiance from every light, shadowed by ray casting (Embree), plus optional
// ambient occlusion. The rest of each chart's rectangle is filled by dilating its texels outward ring by
// ring, so that bilinear filtering inside a chart never reads another chart's values.
#pragma once

#include "texgraph/image.hpp"
#include "texgraph/lightmap_chart.hpp"
#include "texgraph/lightmap_pack.hpp"
#include "texgraph/lightmap_scene.hpp"
#include "texgraph/mesh.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

namespace texgraph::lightmap {

struct BakeOptions {
    ChartingOptions charting;
    PackOptions packing;
    std::optional<int> aoSamples; // overrides the scene's ambientOcclusion.samples
    // Indirect light by Monte Carlo path tracing with Embree: `samples` cosine-weighted paths per texel,
    // each bouncing diffusely off up to `bounces` surfaces (by their albedo), lit at every vertex by the
    // punctual lights and one light sample of the emissive surfaces, and by the sky where it escapes. The
    // random numbers come from `seed` and the texel alone, so a bake is the same on any number of threads.
    // Skipped when the scene has nothing it would add (no sky, no emission, no albedo or no light).
    int bounces = 1;        // [0, 16]; 0: direct light only (the sky and emitters still reach the texel)
    int samples = 64;       // [1, 65536]
    std::uint32_t seed = 1; // of the indirect light's paths
    int threads = 0;              // 0: one per hardware thread
    // Called from the calling thread with the stage ("charting", "baking", "dilating") and the fraction of
    // it done, at most about ten times a second and always at 1.
    std::function<void(std::string_view stage, double fraction)> progress;
};

// How a texel got its value.
enum class TexelKind : std::uint8_t {
    Empty,   // in no chart's rectangle: zero
    Covered, // its centre lies in one of its chart's triangles: baked there
    Dilated, // in its chart's rectangle but not covered: copied outward from covered texels
};

struct Atlas {
    Image irradiance;              // RGB, linear float (F32), top row first
    std::vector<int> owner;        // per texel: the chart (index into BakeResult::packed.charts) or -1
    std::vector<TexelKind> kind;   // per texel
    std::vector<int> dilationRing; // per texel: 0 for covered, the ring number for dilated, -1 for empty
    int size() const { return irradiance.width; }
};

// A mesh with its light-map coordinates: vertices shared by two charts are split, so `geometry` has one
// vertex per (chart, input vertex) with uv1 set; its triangles are the input's, in the same order.
struct BakedMesh {
    MeshData geometry;
    std::vector<std::uint32_t> sourceVertex; // for each vertex, the input vertex it copies
    int atlas = -1;                          // the atlas its uv1 refers to; -1 when it has no charts
};

struct BakeStats {
    std::size_t coveredTexels = 0;
    std::size_t dilatedTexels = 0;
    std::size_t skippedTriangles = 0; // zero-area or non-finite
    std::size_t fallbackTexels = 0;   // charts (slivers) whose triangles held no texel centre: see bake
    std::uint64_t shadowRays = 0;
    std::uint64_t occlusionRays = 0;
    std::uint64_t pathRays = 0;          // the indirect light's path segments and their light samples
    std::size_t emissiveTriangles = 0;   // the area lights
    // The indirect light's noise: the root mean square of the texels' standard errors (of their
    // luminance, from the spread of their samples) over the mean luminance of the baked texels; 0 when
    // nothing was sampled.
    double noise = 0.0;
    double chartingSeconds = 0; // charts, packing, light-map coordinates and the texels' surface points
    double bakingSeconds = 0;   // lighting: Embree's scene and the rays
    double dilationSeconds = 0;
};

struct BakeResult {
    PackedCharts packed;
    std::vector<Atlas> atlases;
    std::vector<BakedMesh> meshes; // one per scene mesh, in order
    BakeStats stats;
};

// The charting options bake uses: `options.charting`, with smallChartSide set to 4 texels at the packing's
// density when it is 0 (a chart narrower than that gets too few texels to show its light).
ChartingOptions bakeChartingOptions(const BakeOptions& options);

// Charts, packs and bakes `scene`. Texels of a chart whose triangles contain no texel centre at all (a
// sliver thinner than a texel) are still baked: the texel holding the centroid of the chart's largest
// triangle is baked at that centroid, and the rest of the chart's rectangle is dilated from it. Throws
// texgraph::Error for bad options, an oversized triangle or mesh (packCharts) and Embree failures.
BakeResult bake(const Scene& scene, const BakeOptions& options);

// The light-map coordinates of `mesh`'s vertices, split per chart (the first step of bake, exposed for
// tests and importers).
BakedMesh assignLightmapUvs(const MeshData& mesh, int meshIndex, const PackedCharts& packed, int atlasSize);

// A picture of an atlas for people: linear irradiance scaled so that the 99th percentile of the covered
// texels' luminance maps to 1 (an exposure), clamped to [0, 1] and sRGB-encoded, as 8-bit RGB; texels in no
// chart are dark blue, so that the charts stand out.
Image previewImage(const Atlas& atlas);
// The irradiance that maps to 1 in the preview (the 99th percentile of the covered texels' luminance; 1 for
// an atlas without light).
float previewScale(const Atlas& atlas);

// The light map as a texture other glTF viewers read (MOZ_lightmap's, as PNG): irradiance / scale,
// sRGB-encoded 8-bit RGB, `scale` the largest channel of any texel a lookup inside a chart reads (covered
// or dilated), so that nothing clips; empty texels black. A texel times `scale` is the irradiance.
struct LightmapTexture {
    Image image;
    float scale = 1.0f;
};
LightmapTexture lightmapTexture(const Atlas& atlas);

} // namespace texgraph::lightmap
