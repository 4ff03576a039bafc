// glTexGen and the texture matrix in double precision, written from the reference page's formulas.
#include "reference/reference_technique.hpp"
#include "technique/eye_planes.hpp"
#include "texgraph/environment_map.hpp"
#include "texgraph/error.hpp"

#include <cmath>

namespace texgraph {
namespace {

glm::dvec4 linearTexGen(const std::array<glm::vec4, 4>& planes, const glm::dmat4& planeTransform,
                        const glm::dvec4& position) {
    glm::dvec4 coord;
    for (int i = 0; i < 4; ++i)
        coord[i] = glm::dot(glm::dvec4(planes[static_cast<std::size_t>(i)]) * planeTransform, position);
    // A zero q plane means q is not generated and stays 1, as with GL's default of generating s and t only
    // (shaders/include/texgen.glsl does the same).
    if (planes[3] == glm::vec4(0.0f)) coord.w = 1.0;
    return coord;
}

glm::dvec3 eyeDirection(const glm::dvec4& eyePosition) {
    return glm::normalize(glm::dvec3(eyePosition) / eyePosition.w);
}

// r = u - 2 n (n . u): the view direction u (eye to vertex) reflected off the normal.
glm::dvec3 reflection(const ReferenceVertex& vertex) {
    const glm::dvec3 u = eyeDirection(vertex.eyePosition);
    const glm::dvec3& n = vertex.eyeNormal;
    return u - 2.0 * n * glm::dot(n, u);
}

glm::dvec4 sphereMap(const ReferenceVertex& vertex) {
    const glm::dvec3 r = reflection(vertex);
    const double m = 2.0 * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    return {r.x / m + 0.5, r.y / m + 0.5, 0.0, 1.0};
}

glm::dvec4 sourceCoordinate(TexCoordSource source, const TexCoordDesc& texCoord,
                            const ReferenceVertex& vertex);

} // namespace

// Texgen per coordinate: coordinate i from mode i where it is not OFF, else from the source.
glm::dvec4 referenceTexCoord(const TexCoordDesc& texCoord, const ReferenceVertex& vertex) {
    glm::dvec4 coordinate = sourceCoordinate(texCoord.source, texCoord, vertex);
    for (int i = 0; i < 4; ++i)
        if (const TexGenMode mode = texCoord.perCoordinate[static_cast<std::size_t>(i)];
            mode != TexGenMode::Off)
            coordinate[i] = sourceCoordinate(texGenModeSource(mode), texCoord, vertex)[i];
    return coordinate;
}

namespace {

glm::dvec4 sourceCoordinate(TexCoordSource source, const TexCoordDesc& texCoord,
                            const ReferenceVertex& vertex) {
    switch (source) {
    case TexCoordSource::Uv0:
        return {vertex.uv0, 0.0, 1.0};
    case TexCoordSource::Uv1:
        return {vertex.uv1, 0.0, 1.0};
    case TexCoordSource::Uv2:
        return {vertex.uv2, 0.0, 1.0};
    case TexCoordSource::Uv3:
        return {vertex.uv3, 0.0, 1.0};
    case TexCoordSource::ObjectLinear:
        return linearTexGen(texCoord.planes, glm::dmat4(1.0), vertex.objectPosition);
    case TexCoordSource::EyeLinear:
        return linearTexGen(texCoord.planes, eyePlaneTransform(texCoord.eyePlaneModelView),
                            vertex.eyePosition);
    case TexCoordSource::SphereMap:
        return sphereMap(vertex);
    case TexCoordSource::ReflectionMap:
        return {reflection(vertex), 1.0};
    case TexCoordSource::NormalMap:
        return {vertex.eyeNormal, 1.0};
    case TexCoordSource::EnvironmentCube:
        return {glm::normalize(vertex.eyeToWorld * reflection(vertex)), 1.0};
    case TexCoordSource::EnvironmentSphere:
        return {environmentCoordinate(EnvironmentMapKind::Sphere, vertex.eyeToWorld * reflection(vertex)).st,
                0.0, 1.0};
    case TexCoordSource::EnvironmentLatLong:
        return {environmentCoordinate(EnvironmentMapKind::LatLong, vertex.eyeToWorld * reflection(vertex)).st,
                0.0, 1.0};
    case TexCoordSource::EnvironmentParaboloidFront:
        return {paraboloidCoordinate(0, vertex.eyeToWorld * reflection(vertex)), 0.0, 1.0};
    case TexCoordSource::EnvironmentParaboloidBack:
        return {paraboloidCoordinate(1, vertex.eyeToWorld * reflection(vertex)), 0.0, 1.0};
    }
    throw Error("referenceTexCoord: unknown texture-coordinate source");
}

} // namespace

glm::dvec2 applyTextureMatrix(const glm::mat4& textureMatrix, glm::dvec4 coord) {
    const glm::dvec4 transformed = glm::dmat4(textureMatrix) * coord;
    return glm::dvec2(transformed) / transformed.w;
}

} // namespace texgraph
