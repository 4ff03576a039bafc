// Environment maps from files and from other maps, on the CPU: six cube faces, a horizontal cross, an
// equirectangular (lat/long) image such as a Radiance HDR, and any representation resampled into any other.
// The results are linear RGBA float in the map frame of environment_map.hpp, where +z is up.
//
// Files follow the common conventions, not the engine's: cube faces and crosses are laid out for a +y-up
// world (OpenGL's and Vulkan's cube faces as skybox tools write them), equirectangular images have the +y
// pole on their top row and azimuth growing to the right. Loading turns them into the z-up map frame: a file
// direction (x, y, z) is the map direction (x, -z, y), so the file's sky is the map's +z.
#pragma once

#include "texgraph/environment_map.hpp"

#include <filesystem>
#include <optional>
#include <string_view>

namespace texgraph {

// Where an environment map's contents come from: the closed-form environment (proceduralEnvironment), six
// face images in a folder, a horizontal cross, an equirectangular image, or the scene around the object,
// rendered on the device (environment_capture.hpp) and handed to the renderer with the frame.
enum class EnvironmentOrigin { Procedural, CubeFaces, CubeCross, Equirectangular, Scene };
std::string_view environmentOriginName(EnvironmentOrigin origin); // "PROCEDURAL", "CUBE_FACES", ...
std::optional<EnvironmentOrigin> environmentOriginFromName(std::string_view name);
inline constexpr EnvironmentOrigin kEnvironmentOrigins[] = {
    EnvironmentOrigin::Procedural, EnvironmentOrigin::CubeFaces, EnvironmentOrigin::CubeCross,
    EnvironmentOrigin::Equirectangular, EnvironmentOrigin::Scene};

// The map of `kind` at `size` made from `origin` (`path`: the folder or file; unused for PROCEDURAL). Cube
// files at their own size become `kind` by resampling. SCENE maps are rendered, not made here: an error.
EnvironmentImages makeEnvironment(EnvironmentMapKind kind, int size, EnvironmentOrigin origin,
                                  const std::filesystem::path& path);

// The file direction a map direction is stored under, and back (a quarter turn about x).
glm::dvec3 fileDirectionOfMap(const glm::dvec3& map);
glm::dvec3 mapDirectionOfFile(const glm::dvec3& file);

// A cube map from six square images of one size in `folder`, named px, nx, py, ny, pz, nz with any extension
// OpenImageIO reads (".png", ".hdr", ".exr", ...). sRGB-encoded 8-bit files are decoded to linear. Throws
// texgraph::Error naming the folder and the face that is missing, unreadable or of another size.
EnvironmentImages loadCubeFaces(const std::filesystem::path& folder);

// A cube map from one horizontal cross (4 x 3 faces: +y above +z; -x +z +x -z across; -y below +z).
EnvironmentImages loadCubeCross(const std::filesystem::path& file);

// The radiance of an equirectangular image in a map direction: bilinear, wrapping in azimuth.
Radiance equirectangularRadiance(const std::filesystem::path& file);

// The radiance a map stands for in a direction (sampleEnvironment), as a function.
Radiance radianceOf(const EnvironmentImages& map);

// `map` resampled as `kind` at `size`: each texel the mean of samples x samples bilinear lookups.
EnvironmentImages convertEnvironment(const EnvironmentImages& map, EnvironmentMapKind kind, int size,
                                     int samples = 2);

} // namespace texgraph
