// Precision rescue for texture coordinates far from the origin. A float holds |u| near 2^k in steps of
// 2^(k - 23): at 1e5 that is 1/128, eight texels of a 1024-texel texture, and a device interpolating and
// scaling such coordinates returns garbage (lavapipe: 221/255 off at 65536). REPEAT and MIRRORED_REPEAT do
// not see a shift by an even integer, so the coordinates can be moved next to the origin first, in double
// precision on the CPU, per mesh:
//   - each UV set of the mesh moves by the even integer k nearest the middle of its range;
//   - each stage reading that set takes the shift into its texture matrix (translation += L k, L the
//     matrix's linear part, exactly as the coordinates were), and then drops the even integer part of its
//     translation along each axis it wraps with REPEAT or MIRRORED_REPEAT (so texture-matrix offsets, such as
//     a scroll that has run for hours, are rebased too).
// Everything else keeps its coordinate exactly: a stage that clamps, a projective texture matrix, texgen,
// and the bump and displacement maps (their UV0 is only shifted along axes their samplers wrap).
#pragma once

#include "texgraph/mesh.hpp"
#include "texgraph/technique.hpp"

#include <array>
#include <string>
#include <vector>

namespace texgraph {

struct CoordinateRebase {
    std::array<glm::dvec2, kUvSets> uvShift{}; // subtracted from uv0 .. uv3
    // Per stage of the main chain: subtracted from the texture matrix's (s, t) translation after it has
    // taken the UV shift in.
    std::vector<glm::dvec2> translationDropped;
    std::vector<std::string> notes; // what moved and why, or why not
    bool changesAnything() const;
};

// What rebasing `technique` on `mesh` would do.
CoordinateRebase planCoordinateRebase(const Technique& technique, const MeshData& mesh);

struct RebasedDraw {
    Technique technique;
    MeshData mesh;
    CoordinateRebase rebase;
};

// The technique and mesh with their coordinates rebased: they render the same image, without the precision
// lost far from the origin. Unchanged copies where nothing needs to move.
RebasedDraw rebaseCoordinates(const Technique& technique, const MeshData& mesh);

} // namespace texgraph
