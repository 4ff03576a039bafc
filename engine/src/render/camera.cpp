#include "texgraph/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace texgraph {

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
