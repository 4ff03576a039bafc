#include "texgraph/cube_faces.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace texgraph {

const std::array<CubeFaceAxes, 6>& cubeFaceAxes() {
    // The Vulkan specification's table "Cube map face selection": (major axis, sc, tc) per face.
    static const std::array<CubeFaceAxes, 6> table{{
        {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}},  // +X: sc = -rz, tc = -ry
        {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},  // -X: sc = +rz, tc = -ry
        {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},    // +Y: sc = +rx, tc = +rz
        {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},  // -Y: sc = +rx, tc = -rz
        {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},   // +Z: sc = +rx, tc = -ry
        {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}}, // -Z: sc = -rx, tc = -ry
    }};
    return table;
}

glm::dvec3 cubeFacePoint(int face, double s, double t) {
    const auto& axes = cubeFaceAxes()[static_cast<std::size_t>(face)];
    return glm::dvec3(axes.major) + (2.0 * s - 1.0) * glm::dvec3(axes.s) +
           (2.0 * t - 1.0) * glm::dvec3(axes.t);
}

CubeFaceCoordinate cubeFaceCoordinate(const glm::dvec3& direction) {
    const glm::dvec3 magnitude = glm::abs(direction);
    // The Vulkan specification's order, which lavapipe follows (measured): z wins ties, then y, then x.
    int axis = 0;
    if (magnitude.z >= magnitude.x && magnitude.z >= magnitude.y)
        axis = 2;
    else if (magnitude.y >= magnitude.x)
        axis = 1;
    if (magnitude[axis] == 0.0) return {};
    const int face = 2 * axis + (direction[axis] < 0.0 ? 1 : 0);
    const auto& axes = cubeFaceAxes()[static_cast<std::size_t>(face)];
    const double major = magnitude[axis];
    return {face, (glm::dot(glm::dvec3(axes.s), direction) / major + 1.0) / 2.0,
            (glm::dot(glm::dvec3(axes.t), direction) / major + 1.0) / 2.0};
}

glm::mat4 cubeFaceView(int face, const glm::vec3& center) {
    const auto& axes = cubeFaceAxes()[static_cast<std::size_t>(face)];
    const glm::vec3 x(axes.s), y(-axes.t), z(-axes.major);
    glm::mat4 view(1.0f);
    for (int column = 0; column < 3; ++column) {
        view[column][0] = x[column];
        view[column][1] = y[column];
        view[column][2] = z[column];
    }
    view[3] = glm::vec4(-glm::dot(x, center), -glm::dot(y, center), -glm::dot(z, center), 1.0f);
    return view;
}

glm::mat4 cubeFaceProjection() {
    glm::mat4 projection(0.0f);
    projection[0][0] = 1.0f;  // x_clip = x_eye
    projection[1][1] = 1.0f;  // y_clip = y_eye
    projection[2][2] = -0.5f; // z_clip = w / 2: depth 0.5
    projection[2][3] = -1.0f; // w_clip = -z_eye, the distance along the face's axis
    return projection;
}

glm::mat4 cubeFaceProjection(float nearPlane, float farPlane) {
    // Right-handed, depth 0 to 1 (Vulkan's): the same x, y and w as above.
    return glm::perspectiveRH_ZO(glm::radians(90.0f), 1.0f, nearPlane, farPlane);
}

MeshData makeCubeCaptureBox() {
    MeshData mesh;
    const glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int face = 0; face < 6; ++face) {
        const auto& axes = cubeFaceAxes()[static_cast<std::size_t>(face)];
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        for (const auto& uv : corners) {
            Vertex vertex;
            vertex.position = glm::vec3(cubeFacePoint(face, uv.x, uv.y));
            vertex.normal = -glm::vec3(axes.major);
            vertex.tangent = glm::vec4(glm::vec3(axes.s), 1.0f);
            vertex.uv0 = vertex.uv1 = uv;
            mesh.vertices.push_back(vertex);
        }
        for (std::uint32_t index : {0u, 1u, 2u, 0u, 2u, 3u})
            mesh.indices.push_back(base + index);
    }
    return mesh;
}

} // namespace texgraph
