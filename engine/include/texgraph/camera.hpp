// A look-at perspective camera with z up, producing the clip-space convention the engine renders with
// (right-handed, depth 0..1, y up; RenderTarget flips the viewport so images come out upright).
#pragma once

#include <glm/glm.hpp>

namespace texgraph {

struct Camera {
    glm::vec3 eye{0.0f, -5.0f, 2.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 0.0f, 1.0f};
    float fovYDegrees = 45.0f;
    float nearPlane = 0.1f;
    float farPlane = 100.0f;
    // > 0: an orthographic camera showing this half-height of the view plane (tests map pixels to texture
    // coordinates exactly with it); 0: perspective with fovYDegrees.
    float orthographicHalfHeight = 0.0f;

    // Looks down -z at the square [-1,1]^2 of the z = 0 plane, which exactly fills a square target: pixel
    // centres map linearly to positions, so tests and image viewers know which texture coordinate each shows.
    static Camera orthographicOverSquare();

    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
    glm::mat4 viewProjection(float aspect) const { return projection(aspect) * view(); }
};

struct DirectionalLight {
    glm::vec3 towardsLight{0.3f, -0.5f, 0.8f}; // normalized when used
    glm::vec3 color{1.0f};
    glm::vec3 ambient{0.15f};
};

} // namespace texgraph
