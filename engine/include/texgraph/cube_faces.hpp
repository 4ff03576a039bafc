// The cube-map face layout, in one table: which face a direction selects and where on that face it lands
// (Vulkan's cube-map face selection, the same as OpenGL's), the matrices that render a face, and the box a
// cube-map pass draws. The renderer, the shader's sampling and the CPU reference all follow this table.
#pragma once

#include "texgraph/mesh.hpp"

#include <array>
#include <glm/glm.hpp>

namespace texgraph {

// Face f (Vulkan layer order +X, -X, +Y, -Y, +Z, -Z) is hit by directions whose largest-magnitude component
// is along `major`; there sc = s . d and tc = t . d, and the face coordinate is
// (sc / |ma| + 1) / 2, (tc / |ma| + 1) / 2, with s growing along image columns and t along rows.
struct CubeFaceAxes {
    glm::ivec3 major;
    glm::ivec3 s;
    glm::ivec3 t;
};
const std::array<CubeFaceAxes, 6>& cubeFaceAxes();

// The point of the unit box (faces at distance 1 from the centre) at face coordinate (s, t) in [0, 1] of
// `face`; coordinates outside [0, 1] continue the face's plane.
glm::dvec3 cubeFacePoint(int face, double s, double t);

struct CubeFaceCoordinate {
    int face = 0;
    double s = 0.5, t = 0.5;
};
// The face a direction selects and its face coordinate. Ties between equal magnitudes go to z, then y, then
// x, as in Vulkan's face-selection table. The zero direction selects +X at its centre.
CubeFaceCoordinate cubeFaceCoordinate(const glm::dvec3& direction);

// The eye space a face is rendered in: x along the face's s, y against its t (the render target's rows grow
// downwards), looking down -z along `major`. It is a mirror image of world space (cube maps are laid out as
// seen from inside), so front faces flip: cube passes draw without culling.
glm::mat4 cubeFaceView(int face, const glm::vec3& center);
// A 90-degree frustum whose clip w is the distance along the face's axis and whose depth is constant (0.5):
// the box a cube pass draws is convex and seen from inside, so nothing needs a depth test.
glm::mat4 cubeFaceProjection();
// The same frustum with depth from `nearPlane` (0) to `farPlane` (1), for faces that see a scene, where what
// is nearer must hide what is behind it.
glm::mat4 cubeFaceProjection(float nearPlane, float farPlane);

// The inside of the unit box, 4 vertices per face: position on the box, inward normal, uv0 = uv1 = that
// face's (s, t), white vertex colour, tangent along s.
MeshData makeCubeCaptureBox();

} // namespace texgraph
