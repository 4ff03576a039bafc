// The texture matrix built the way GL programs built theirs with glTranslate/glRotate/glScale in
// GL_TEXTURE matrix mode. Rotation and scale act about the texture's centre (0.5, 0.5), so that rotating or
// zooming a texture does not also slide it; the offset is applied last, in texture units:
//   translate(offset) * translate(0.5, 0.5) * rotateZ(degrees) * scale(scale) * translate(-0.5, -0.5)
#include "texgraph/technique.hpp"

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

} // namespace texgraph
