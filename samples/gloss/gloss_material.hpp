// Gloss-mapped materials (shared by texgraph-gloss and the demo): the diffuse term times a colour texture,
// plus the specular term alone scaled per texel by a gloss map in an extra pass, added. In the MULTIPASS form
// the specular pass is added in the framebuffer (ONE, ONE); in MULTITEXTURE it is one shader.
#pragma once

#include "texgraph/camera.hpp"
#include "texgraph/mesh.hpp"
#include "texgraph/technique.hpp"

#include <glm/glm.hpp>

namespace texgraph::samples {

struct GlossLook {
    ProceduralTexture color;  // the surface's colour texture
    ProceduralTexture gloss;  // luminance: 1 polished, 0 dull (worn, rusty)
    glm::vec3 specular{0.7f}; // the highlight's colour where the gloss map is 1
    float shininess = 150.0f; // a tight highlight: the square spans about 15 degrees of view
};

// A worn tile floor: tiles whose polish is worn away in patches (value noise).
inline GlossLook wornTiles() {
    return {.color = {.kind = ProceduralKind::Checker,
                      .size = 256,
                      .cells = 8,
                      .colorA = {0.75f, 0.7f, 0.6f, 1},
                      .colorB = {0.4f, 0.33f, 0.3f, 1}},
            .gloss = {.kind = ProceduralKind::Noise, .size = 256, .cells = 3, .seed = 11}};
}

// Steel panels with rusty spots: grey panels with rust-brown seams, dull where the gloss map says rust.
inline GlossLook rustySteel() {
    return {.color = {.kind = ProceduralKind::Bricks,
                      .size = 256,
                      .cells = 4,
                      .colorA = {0.55f, 0.56f, 0.58f, 1},
                      .colorB = {0.45f, 0.25f, 0.12f, 1}},
            .gloss = {.kind = ProceduralKind::Noise, .size = 256, .cells = 5, .seed = 4},
            .specular = {0.8f, 0.75f, 0.7f},
            .shininess = 250.0f};
}

// `glossMapped` false: the same specular term everywhere (the gloss map replaced by white), for comparison.
inline Technique glossTechnique(const GlossLook& look, bool glossMapped) {
    Technique technique;
    technique.name = glossMapped ? "gloss mapped" : "uniform gloss";
    technique.primary = PrimaryColor::DiffusePerPixel;
    // Diffuse below 1, so that the lit colour leaves room for the highlight before it clamps.
    technique.material = {
        .diffuse = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f), .specular = look.specular, .shininess = look.shininess};
    Stage color;
    color.texture.procedural = look.color;
    color.mode = EnvMode::Modulate;
    Stage gloss;
    gloss.texture.procedural = look.gloss;
    if (!glossMapped) gloss.texture.procedural = {.kind = ProceduralKind::Checker, .size = 4, .cells = 1};
    gloss.texture.baseFormat = BaseFormat::Luminance;
    gloss.texture.colorSpace = ColorSpace::Linear;
    gloss.mode = EnvMode::Modulate;
    Stage addSpecular;
    addSpecular.texture = {.kind = TextureSource::Kind::Pass, .pass = "specular"};
    addSpecular.mode = EnvMode::Add;
    technique.stages = {color, addSpecular};
    technique.passes = {{.name = "specular", .stages = {gloss}, .primary = PrimaryColor::SpecularPerPixel}};
    return technique;
}

// A square facing `normal`: a floor tilted so that the frame's light glints off it towards the samples'
// camera.
inline MeshData tiltedSquare(glm::vec3 normal, float half = 1.2f) {
    MeshData mesh = makePlane(half, {0.0f, 0.0f}, {2.0f, 2.0f});
    const glm::vec3 n = glm::normalize(normal);
    const glm::vec3 u = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), n));
    const glm::vec3 v = glm::cross(n, u);
    for (auto& vertex : mesh.vertices) {
        const glm::vec3 p = vertex.position;
        vertex.position = p.x * u + p.y * v + p.z * n;
        vertex.normal = n;
        vertex.tangent = glm::vec4(u, 1.0f);
    }
    return mesh;
}

// The halfway vector between the frame's default light and the samples' camera direction: a square facing
// it shows the highlight in its middle.
inline glm::vec3 glintNormal() {
    return glm::normalize(glm::normalize(DirectionalLight{}.towardsLight) +
                          glm::normalize(glm::vec3(0, -4, 2)));
}

} // namespace texgraph::samples
