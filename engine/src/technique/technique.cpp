// The texture matrix built the way GL programs built theirs with glTranslate/glRotate/glScale in
// GL_TEXTURE matrix mode. Rotation and scale act about the texture's centre (0.5, 0.5), so that rotating or
// zooming a texture does not also slide it; the offset is applied last, in texture units:
//   translate(offset) * translate(0.5, 0.5) * rotateZ(degrees) * scale(scale) * translate(-0.5, -0.5)
#include "texgraph/technique.hpp"

#include "texgraph/error.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace texgraph {

PrimaryColorInfo primaryColorInfo(PrimaryColor primary) {
    switch (primary) {
    case PrimaryColor::VertexColor:
    case PrimaryColor::Material:
        return {};
    case PrimaryColor::LightingPerVertex:
        return {.lit = true, .perVertex = true, .diffuseWeight = 1.0, .specularWeight = 1.0};
    case PrimaryColor::LightingPerPixel:
        return {.lit = true, .perVertex = false, .diffuseWeight = 1.0, .specularWeight = 1.0};
    case PrimaryColor::DiffusePerVertex:
        return {.lit = true, .perVertex = true, .diffuseWeight = 1.0, .specularWeight = 0.0};
    case PrimaryColor::DiffusePerPixel:
        return {.lit = true, .perVertex = false, .diffuseWeight = 1.0, .specularWeight = 0.0};
    case PrimaryColor::SpecularPerVertex:
        return {.lit = true, .perVertex = true, .diffuseWeight = 0.0, .specularWeight = 1.0};
    case PrimaryColor::SpecularPerPixel:
        return {.lit = true, .perVertex = false, .diffuseWeight = 0.0, .specularWeight = 1.0};
    case PrimaryColor::SurfaceNormal:
    case PrimaryColor::SurfacePosition:
    case PrimaryColor::SurfaceTexCoord0:
    case PrimaryColor::SurfaceTexCoord1:
        return {};
    }
    return {};
}

glm::mat4 textureMatrixFrom(glm::vec2 offset, glm::vec2 scale, float rotationDegrees) {
    const glm::vec3 centre(0.5f, 0.5f, 0.0f);
    glm::mat4 matrix = glm::translate(glm::mat4(1.0f), glm::vec3(offset, 0.0f));
    matrix = glm::translate(matrix, centre);
    matrix = glm::rotate(matrix, glm::radians(rotationDegrees), glm::vec3(0.0f, 0.0f, 1.0f));
    matrix = glm::scale(matrix, glm::vec3(scale, 1.0f));
    return glm::translate(matrix, -centre);
}

Light lightFrom(const DirectionalLight& frameLight) {
    return Light{.position = glm::vec4(frameLight.towardsLight, 0.0f),
                 .diffuse = frameLight.color,
                 .specular = frameLight.color,
                 .ambient = frameLight.ambient};
}

Light techniqueLight(const Technique& technique, const DirectionalLight& frameLight) {
    return technique.light.value_or(lightFrom(frameLight));
}

TexCoordSource texGenModeSource(TexGenMode mode) {
    switch (mode) {
    case TexGenMode::ObjectLinear:
        return TexCoordSource::ObjectLinear;
    case TexGenMode::EyeLinear:
        return TexCoordSource::EyeLinear;
    case TexGenMode::SphereMap:
        return TexCoordSource::SphereMap;
    case TexGenMode::ReflectionMap:
        return TexCoordSource::ReflectionMap;
    case TexGenMode::NormalMap:
        return TexCoordSource::NormalMap;
    case TexGenMode::Off:
        break;
    }
    throw Error("texgen mode OFF generates no coordinate");
}

int uvSetOf(TexCoordSource source) {
    switch (source) {
    case TexCoordSource::Uv0:
        return 0;
    case TexCoordSource::Uv1:
        return 1;
    case TexCoordSource::Uv2:
        return 2;
    case TexCoordSource::Uv3:
        return 3;
    default:
        return -1;
    }
}

bool generatesCoordinates(const TexCoordDesc& texCoord) {
    for (TexGenMode mode : texCoord.perCoordinate)
        if (mode != TexGenMode::Off) return true;
    return uvSetOf(texCoord.source) < 0;
}

} // namespace texgraph
