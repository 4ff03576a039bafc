// The double-precision reference for environment mapping: what a perfect mirror shows at each pixel, the
// radiance of an environment in the reflected direction R = 2 (N . V) N - V worked out from the mesh and
// view (the nearest fragment's interpolated position and normal), and a render's error against it.
#pragma once

#include "texgraph/environment_map.hpp"
#include "texgraph/image.hpp"
#include "texgraph/mesh.hpp"
#include "texgraph/reference_raster.hpp"

#include <cstddef>
#include <functional>

namespace texgraph {

struct MirrorError {
    double rms = 0.0, max = 0.0; // in 1/255 of full scale, over the mesh's reliably covered pixels
    std::size_t compared = 0;
    double spread = 0.0; // how much the expected image varies: the RMS of its values about their mean
};

// `rendered` (linear colour, RGB compared) against the radiance a mirror `mesh` reflects under `view`; with
// `only`, over the pixels whose reflected direction it accepts (a seam, a pole).
MirrorError compareMirrorWithExact(const Image& rendered, const MeshData& mesh, const MeshView& view,
                                   const Radiance& radiance,
                                   const std::function<bool(const glm::dvec3&)>& only = {});

} // namespace texgraph
