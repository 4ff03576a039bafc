// The environment a program is given on its command line, the same way in every program that takes one:
// "procedural", a folder of six cube faces (px, nx, py, ny, pz, nz), a 2:1 equirectangular image (a
// Radiance .hdr, an .exr, ...) or a 4:3 horizontal cross.
#pragma once

#include "texgraph/environment_map.hpp"
#include "texgraph/technique.hpp"

#include <string>

namespace texgraph::program {

// What `spec` names, as a texture source of a cube map of `size`. Throws texgraph::Error for a file that
// cannot be read.
TextureSource environmentSource(const std::string& spec, int size);
EnvironmentImages loadEnvironment(const TextureSource& source);

} // namespace texgraph::program
