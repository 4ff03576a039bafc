// The lecture's environment-mapped techniques as plain data, for any representation: a mirror that shows an
// environment map in the reflected direction, and a partially reflective surface that mixes its own colour
// with that reflection by a reflectivity. One description each; compile() lowers it to one multi-texture
// pass or to passes that combine in the framebuffer.
#pragma once

#include "texgraph/environment_map.hpp"
#include "texgraph/environment_sources.hpp"
#include "texgraph/technique.hpp"

#include <string>

namespace texgraph {

struct ReflectionDesc {
    EnvironmentMapKind map = EnvironmentMapKind::Cube;
    EnvironmentOrigin from = EnvironmentOrigin::Procedural;
    std::string path; // the files of CUBE_FACES, CUBE_CROSS, EQUIRECTANGULAR
    int size = 128;
    Evaluation evaluation = Evaluation::PerPixel; // where R and the map coordinate are computed
    bool mipmaps = false;                         // trilinear filtering of the map (not for SCENE maps)
    // 1: a mirror. Less: the surface's own colour shows through, (1 - reflectivity) of it.
    float reflectivity = 1.0f;
    TextureSource surface; // the surface's colour where reflectivity < 1, on UV0
};

// The stages, in order:
//   CUBE, SPHERE, LAT_LONG  the map, REPLACE (one unit);
//   DUAL_PARABOLOID         the back map as RGB, REPLACE; then the front map, DECAL, laid over it by its
//                           alpha (1 on its disc, 0 beyond): two units, or two passes in multi-pass, the
//                           lecture's "needs multiple passes";
//   reflectivity < 1        then the surface's texture, INTERPOLATE(PREVIOUS, TEXTURE, CONSTANT alpha =
//                           reflectivity): a framebuffer blend by the source alpha in multi-pass.
Technique reflectiveTechnique(const std::string& name, const ReflectionDesc& desc);

} // namespace texgraph
