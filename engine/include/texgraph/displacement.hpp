// Displacement mapping (the lecture's "Displacement Mapping": "actually go and modify the surface geometry,
// and re-calculate the normals"), in its CPU form: every triangle pre-tessellated into level x level
// triangles, each new vertex moved along its normal by scale x height(u, v), and the normals recomputed
// from the displaced triangles. Points on a triangle's edges depend on that edge's two vertices only, and a
// point is displaced once for all triangles (also across uv seams, whose two sides read the height at
// different uv): neighbouring triangles meet exactly, so the surface has no cracks.
#pragma once

#include "texgraph/image.hpp"
#include "texgraph/mesh.hpp"
#include "texgraph/sampler_desc.hpp"
#include "texgraph/technique.hpp"

#include <filesystem>
#include <functional>

namespace texgraph {

// A height over uv0, in the units of the height texture (scaled by DisplacementOptions::scale).
using HeightFunction = std::function<double(double u, double v)>;

// The first channel of `image`, bilinear between texel centres, wrapping as `wrapU` and `wrapV` say; a NaN
// texel reads as 0.
HeightFunction bilinearHeight(const Image& image, Wrap wrapU, Wrap wrapV);
// The height a texture source stands for: SINE_BUMPS in closed form, anything else its image, bilinear.
HeightFunction heightFunctionOf(const TextureSource& source, const SamplerDesc& sampler,
                                const std::filesystem::path& baseDir = {});

struct DisplacementOptions {
    int level = 4;      // each triangle becomes level x level triangles; 1 keeps the triangles
    float scale = 1.0f; // world units per unit of height
};

// The displaced mesh. Vertices are shared where position and uv0 agree exactly, and their normals are the
// area-weighted mean of the displaced triangles around them (an unusable mean keeps the interpolated
// normal). dPdu and dPdv are recomputed from the displaced triangles. Throws texgraph::Error for a level
// below 1 or above 256, or an index beyond the vertices.
MeshData displaceMesh(const MeshData& mesh, const HeightFunction& height, const DisplacementOptions& options);

} // namespace texgraph
