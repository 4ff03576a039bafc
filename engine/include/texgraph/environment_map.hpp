// The four environment-map representations of the lecture, in one table: for each, where a direction lands
// (its layer and texture coordinate) and which direction a texture coordinate stands for. Everything that
// makes, converts, samples or measures an environment map goes through these functions, in double precision
// here; the shaders' indexing mirrors them and is tested against them.
//
// Directions are in the map's own frame, unit length or not (only the direction counts):
//   Cube            Vulkan's cube layout (cube_faces.hpp): six layers, +X -X +Y -Y +Z -Z.
//   Sphere          the photograph of a mirror ball under an orthographic camera looking down -z (the viewer
//                   at +z): s = Rx / m + 1/2, t = 1/2 - Ry / m, m = 2 sqrt(Rx^2 + Ry^2 + (Rz + 1)^2). One
//                   layer; the whole rim of the image is the one direction (0, 0, -1).
//   LatLong         the lecture's 1976 form: s = (1 + atan2(Ry, Rx) / pi) / 2, t = (1 - Rz) / 2 (so that the
//                   image's top row, t = 0, is the +z pole): the rows are equal-area bands. One layer.
//   DualParaboloid  two layers, front (Rz >= 0) and back (Rz < 0), each the image of a paraboloid mirror:
//                   s = Rx / (2 (1 + |Rz|)) + 1/2, t = 1/2 - Ry / (2 (1 + |Rz|)); the two meet on the circle
//                   of radius 1/2, continuous across Rz = 0.
// Image rows grow downwards (t = 0 is the top row), as everywhere in the engine.
#pragma once

#include "texgraph/image.hpp"

#include <functional>
#include <glm/glm.hpp>
#include <optional>
#include <string_view>
#include <vector>

namespace texgraph {

enum class EnvironmentMapKind { Cube, Sphere, LatLong, DualParaboloid };

std::string_view
environmentMapKindName(EnvironmentMapKind kind); // "CUBE", "SPHERE", "LAT_LONG", "DUAL_PARABOLOID"
std::optional<EnvironmentMapKind> environmentMapKindFromName(std::string_view name);
inline constexpr EnvironmentMapKind kEnvironmentMapKinds[] = {
    EnvironmentMapKind::Cube, EnvironmentMapKind::Sphere, EnvironmentMapKind::LatLong,
    EnvironmentMapKind::DualParaboloid};

int environmentLayerCount(EnvironmentMapKind kind); // 6, 1, 1, 2

struct EnvironmentCoordinate {
    int layer = 0;
    glm::dvec2 st{0.5, 0.5};
};

// Where `direction` lands. Every input gives a finite coordinate: a zero or non-finite direction is taken as
// +z; the sphere map's singular direction (0, 0, -1), and directions within rounding of it, land on the rim
// at (1, 1/2); lat/long's poles (Rx = Ry = 0) land at s = 1/2.
EnvironmentCoordinate environmentCoordinate(EnvironmentMapKind kind, const glm::dvec3& direction);

// One paraboloid's coordinate whatever the side of `direction` (the two-map form, where each map is a texture
// unit of its own): layer 0 the front (+z) map, 1 the back one. Directions that face the other map land
// outside the disc (radius 1 in (2s - 1, 1 - 2t)): past the rim the point slides towards the image's corner
// in its quadrant, reached at radius 1.25, so that a lookup reads transparent texels (the disc is inscribed:
// straight out along an axis there are none); (0, 0, -1) for the front map lands on the corner (1, 0).
glm::dvec2 paraboloidCoordinate(int layer, const glm::dvec3& direction);

// The unit direction a coordinate of `layer` stands for, or nothing where the image holds no direction
// (outside the sphere map's and the paraboloids' discs). Coordinates outside [0, 1] continue the formulas (a
// cube face's plane, lat/long's rows past the poles clamp).
std::optional<glm::dvec3> environmentDirection(EnvironmentMapKind kind, int layer, const glm::dvec2& st);

// The solid angle of one texel of a width x height layer at texel centre `st`, in steradians, to first order:
// |dR/ds x dR/dt| / (width height), R the unit direction. Zero where the image holds no direction.
double texelSolidAngle(EnvironmentMapKind kind, int layer, const glm::dvec2& st, int width, int height);

// How stretched a texel is: the ratio of the largest to the smallest angle that one texel step covers in any
// two orthogonal directions (1: a square texel stays square on the sphere). Infinite where one step covers
// none.
double texelAnisotropy(EnvironmentMapKind kind, int layer, const glm::dvec2& st, int width, int height);

// How uneven a representation samples directions at a resolution, over the texels whose centres hold a
// direction: the largest over the smallest texel solid angle, the worst texel's anisotropy, and how much of
// the sphere those texels cover (4 pi for a complete representation, up to the discretization).
struct SamplingUniformity {
    double largestOverSmallest = 0.0;
    double worstAnisotropy = 0.0;
    double largest = 0.0, smallest = 0.0; // steradians
    double totalSolidAngle = 0.0;
    std::size_t texels = 0;
};
SamplingUniformity samplingUniformity(EnvironmentMapKind kind, int size);

// The screen-space step of a lat/long coordinate `st` that sampling uses in place of the plain difference
// (shaders/include/environment_lookup.glsl's latLongGradients is the same): s's step taken the short way
// round the seam, and no larger than the angle the step covers on the sphere as a share of the full turn,
// so that neither the seam's jump nor the poles' shrinking rows pick the coarsest mip level.
glm::dvec2 latLongGradient(const glm::dvec2& st, glm::dvec2 step);

// The image size of one layer for a nominal size: lat/long is 2 size x size, the others size x size.
glm::ivec2 environmentLayerSize(EnvironmentMapKind kind, int size);

// An environment map on the CPU: one image per layer, linear RGBA float.
struct EnvironmentImages {
    EnvironmentMapKind kind = EnvironmentMapKind::Cube;
    std::vector<Image> layers;
};

using Radiance = std::function<glm::dvec3(const glm::dvec3& direction)>;

// An environment known in closed form, for measuring maps against the exact lookup (+z is up): a sky that
// brightens from the horizon to the zenith over a darker ground, a sun disc of 3 degrees radius at 30 degrees
// elevation with a one-degree soft edge, and dark lines one degree wide every 30 degrees of longitude and
// latitude (smooth, so that a map of enough texels converges to it). Finite for every input.
glm::dvec3 proceduralEnvironment(const glm::dvec3& direction);

// Every layer texel is the mean of radiance over samples x samples points of the texel (directions from
// environmentDirection), alpha 1; texels outside a disc image take the colour of the rim point in their
// direction from the centre, with alpha 0 (so filtering across the rim blends colours, and alpha marks the
// disc).
EnvironmentImages makeEnvironmentImages(EnvironmentMapKind kind, int size, const Radiance& radiance,
                                        int samples = 2);

// Bilinear lookup of a map in `direction` (the texel grid of the layer the direction lands on, clamped to its
// edges; cube faces without seam filtering): what a map of this kind and size returns for a direction.
glm::dvec3 sampleEnvironment(const EnvironmentImages& map, const glm::dvec3& direction);

// The difference between two maps of one kind and size, weighted by each texel's solid angle (so that every
// direction counts once, whatever the representation): RMS and largest over the colour channels, over the
// texels that hold a direction.
struct EnvironmentDifference {
    double rms = 0.0, max = 0.0;
};
EnvironmentDifference compareEnvironments(const EnvironmentImages& a, const EnvironmentImages& b);

} // namespace texgraph
