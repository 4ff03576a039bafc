// The double-precision CPU reference for sampling a cube map by direction, as Vulkan samples cube images:
// the face and face coordinate from cube_faces.hpp, then nearest or bilinear filtering of that face with
// seamless edges (a texel beyond a face's edge is the adjacent face's texel there; one beyond two edges, at
// a corner, is the average of the three texels that meet at that corner).
#pragma once

#include "texgraph/image.hpp"
#include "texgraph/sampler_desc.hpp"

#include <array>
#include <glm/glm.hpp>
#include <span>

namespace texgraph {

// Samples level 0 of the six square faces (Vulkan order +X, -X, +Y, -Y, +Z, -Z) in `direction` with
// `filter`. Values as stored (no decoding). Throws texgraph::Error unless the faces are square and equal.
std::array<double, 4> sampleReferenceCube(std::span<const Image, 6> faces, Filter filter,
                                          const glm::dvec3& direction);

// The texel of face `face` at integer texel coordinates (i, j), where an index outside [0, size) continues
// across the face's edge onto the adjacent face (both outside: the average of the three corner texels).
std::array<double, 4> cubeTexel(std::span<const Image, 6> faces, int face, long long i, long long j);

} // namespace texgraph
