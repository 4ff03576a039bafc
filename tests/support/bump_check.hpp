// The bump-mapping tests' techniques and views: the shading normal drawn as a colour (SURFACE_NORMAL), bumped
// by SINE_BUMPS of kBumpCells periods, and the view each analytic surface is seen in.
#pragma once
#include "texgraph/reference_bump.hpp"
#include "texgraph/reference_raster.hpp"
#include "texgraph/technique.hpp"

#include <cstdint>
#include <string>

namespace texgraph::testing {

inline constexpr int kBumpCells = 4;

// The unbumped shading normal as 0.5 n + 0.5.
Technique normalsTechnique();
// The same, bumped by scale x SINE_BUMPS (256 texels, no mips, bilinear, REPEAT) with `variant` stored as
// `storage`; `uvLength` is the normal map's assumed world length of one unit of uv.
Technique bumpedNormals(BumpVariant variant, BumpStorage storage, float scale, float uvLength);
// A 64-texel SINE_BUMPS height of `cells` periods with row 20 all NaN, written under the test output's
// `folder`: the height texture (linear, no mips) of the NaN-height tests.
TextureSource heightWithNaNRow(const std::string& folder, int cells);
// The plane head-on through the orthographic camera; the sphere and torus from above and to the side.
MeshView bumpView(const SurfaceShape& shape, std::uint32_t size);

} // namespace texgraph::testing
