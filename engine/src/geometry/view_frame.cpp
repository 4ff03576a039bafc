#include "texgraph/view_frame.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace texgraph {
namespace {

constexpr std::string_view kDebugNames[] = {"none",      "base-color", "normal", "metallic", "roughness",
                                            "occlusion", "emissive",   "uv0",    "uv1",      "lightmap"};

} // namespace

std::string_view viewDebugName(ViewDebug view) {
    return kDebugNames[static_cast<std::size_t>(view)];
}

std::optional<ViewDebug> viewDebugFromName(std::string_view name) {
    for (const ViewDebug view : kViewDebugViews)
        if (viewDebugName(view) == name) return view;
    return std::nullopt;
}

ViewLook toneMappedLook(ViewLook look, ToneMapper mapper, IntermediatePrecision intermediate) {
    const bool curved = mapper != ToneMapper::None && look.debug == ViewDebug::None &&
                        intermediate != IntermediatePrecision::Rgba8;
    look.values = curved ? ValueRange::Unbounded : ValueRange::Unit;
    return look;
}

ViewFrame orbitFrame(const ViewScene& scene, float aspect, float yawDegrees, float pitchDegrees,
                     float distance, glm::vec3 pan) {
    const glm::vec3 centre = 0.5f * (scene.boundsMin + scene.boundsMax) + pan;
    const glm::vec3 half = glm::max(0.5f * (scene.boundsMax - scene.boundsMin), glm::vec3(1e-6f));
    const float radius = glm::length(half);
    const float fovY = glm::radians(45.0f);
    const float tanY = std::tan(fovY / 2.0f), tanX = tanY * aspect;
    const float yaw = glm::radians(yawDegrees), pitch = glm::radians(std::clamp(pitchDegrees, -89.0f, 89.0f));
    const glm::vec3 back(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
    const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), back));
    const glm::vec3 up = glm::cross(back, right);
    if (distance <= 0.0f) {
        // The nearest distance at which every corner of the bounds is inside both fields of view.
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 offset(corner & 1 ? half.x : -half.x, corner & 2 ? half.y : -half.y,
                                   corner & 4 ? half.z : -half.z);
            const float towardsCamera = glm::dot(offset, back);
            distance = std::max({distance, towardsCamera + std::abs(glm::dot(offset, right)) / tanX,
                                 towardsCamera + std::abs(glm::dot(offset, up)) / tanY});
        }
        distance *= 1.05f;
    }
    ViewFrame frame;
    frame.eye = centre + distance * back;
    frame.view = glm::lookAtRH(frame.eye, centre, up);
    // The scene lies within radius of the bounds' centre, which is |pan| from the point looked at.
    const float reach = 2.0f * radius + glm::length(pan);
    const float nearPlane = std::max(distance - reach, distance * 1e-3f);
    const float farPlane = distance + reach;
    frame.projection = glm::perspectiveRH_ZO(fovY, aspect, nearPlane, farPlane);
    return frame;
}

ViewFrame cameraFrame(const ViewCamera& camera, float aspect) {
    ViewFrame frame;
    frame.eye = glm::vec3(camera.world[3]);
    frame.view = glm::inverse(camera.world);
    if (camera.orthographic) {
        frame.projection =
            glm::orthoRH_ZO(-camera.xmag, camera.xmag, -camera.ymag, camera.ymag, camera.znear, camera.zfar);
    } else {
        const float farPlane = camera.zfar > 0.0f ? camera.zfar : camera.znear * 1e4f;
        frame.projection =
            glm::perspectiveRH_ZO(camera.yfovRadians, camera.aspectRatio > 0.0f ? camera.aspectRatio : aspect,
                                  camera.znear, farPlane);
    }
    return frame;
}

} // namespace texgraph
