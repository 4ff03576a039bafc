// The lit primary colour in double precision, written from shaders/include/lighting.glsl and
// technique_lighting.glsl.
#include "reference/reference_technique.hpp"

#include <algorithm>
#include <cmath>

namespace texgraph {

glm::dvec4 referenceLitColor(const Material& material, const Light& light, const glm::dvec3& eye,
                             const glm::dvec3& worldPosition, const glm::dvec3& worldNormal,
                             const PrimaryColorInfo& terms, const glm::dvec4& diffuseColor) {
    const glm::dvec3 toEye = glm::normalize(eye - worldPosition);
    // A normal without a usable length faces the viewer (technique_lighting.glsl: a vertex has no face).
    const double lengthSquared = glm::dot(worldNormal, worldNormal);
    const glm::dvec3 normal =
        lengthSquared > 1e-30 && lengthSquared < 1e30 ? worldNormal / std::sqrt(lengthSquared) : toEye;
    // w = 0: a direction towards the light; w = 1: the light's position.
    const glm::dvec3 toLight = glm::normalize(
        light.position.w == 0.0f ? glm::dvec3(light.position) : glm::dvec3(light.position) - worldPosition);
    const double lambert = std::max(glm::dot(normal, toLight), 0.0);
    const glm::dvec3 halfway = glm::normalize(toLight + toEye);
    // No highlight on the unlit side, as the shader: a grazing light would otherwise leak a specular rim.
    const double highlight =
        lambert > 0.0 ? std::pow(std::max(glm::dot(normal, halfway), 0.0), material.shininess) : 0.0;
    const glm::dvec3 diffuse = glm::dvec3(light.ambient) + glm::dvec3(light.diffuse) * lambert;
    const glm::dvec3 color =
        terms.diffuseWeight * glm::dvec3(diffuseColor) * diffuse +
        terms.specularWeight * glm::dvec3(material.specular) * glm::dvec3(light.specular) * highlight;
    // The specular term alone has alpha 1 (technique_lighting.glsl says why).
    const double alpha = terms.diffuseWeight > 0.0 ? diffuseColor.a : 1.0;
    return glm::clamp(glm::dvec4(color, alpha), 0.0, 1.0);
}

glm::dvec4 referenceLitColor(const Material& material, const DirectionalLight& light, const glm::dvec3& eye,
                             const glm::dvec3& worldPosition, const glm::dvec3& worldNormal,
                             const PrimaryColorInfo& terms) {
    return referenceLitColor(material, lightFrom(light), eye, worldPosition, worldNormal, terms,
                             glm::dvec4(material.diffuse));
}

} // namespace texgraph
