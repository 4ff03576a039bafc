#include "texgraph/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace texgraph {

Camera Camera::orthographicOverSquare() {
    return Camera{.eye = {0.0f, 0.0f, 5.0f},
                  .target = {0.0f, 0.0f, 0.0f},
                  .up = {0.0f, 1.0f, 0.0f},
                  .nearPlane = 1.0f,
                  .farPlane = 10.0f,
                  .orthographicHalfHeight = 1.0f};
}

glm::mat4 Camera::view() const {
    return glm::lookAtRH(eye, target, up);
}

glm::mat4 Camera::projection(float aspect) const {
    if (orthographicHalfHeight > 0.0f) {
        const float h = orthographicHalfHeight, w = h * aspect;
        return glm::orthoRH_ZO(-w, w, -h, h, nearPlane, farPlane);
    }
    return glm::perspectiveRH_ZO(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
}

} // namespace texgraph
