// texgraph-texgen: the five glTexGen modes on a coarse torus (24 x 12 quads), each evaluated per vertex (top
// row, interpolated as classic OpenGL did) and per pixel (bottom row). Columns: OBJECT_LINEAR (s, t from the
// object's x and y: a checker projected from above), EYE_LINEAR (from the eye-space x and y: the checker is
// fixed to the screen), SPHERE_MAP, REFLECTION_MAP and NORMAL_MAP (s, t from r's or n's x and y, mapped from
// [-1, 1] to [0, 1] by the texture matrix). The checker has 7 cells, so that s or t = 1/2 (where n or r has
// x or y = 0, e.g. on the whole top ring of the tube) is not a cell edge. The linear modes are linear in
// position, so both rows agree; the direction-based modes show the facets of per-vertex interpolation.
#include "technique_sample.hpp"
#include "texgraph/mesh.hpp"

#include <iostream>

namespace {

using namespace texgraph;

Technique texgenTechnique(TexCoordSource source, Evaluation evaluation) {
    Stage stage;
    stage.texture.procedural = {.kind = ProceduralKind::Checker,
                                .size = 256,
                                .cells = 7,
                                .colorA = {1.0f, 0.95f, 0.8f, 1.0f},
                                .colorB = {0.1f, 0.25f, 0.6f, 1.0f}};
    stage.texture.baseFormat = BaseFormat::Rgb;
    stage.texCoord.source = source;
    stage.texCoord.evaluation = evaluation;
    switch (source) {
    case TexCoordSource::ObjectLinear: // s = x / 2 + 1/2, t = -y / 2 + 1/2
        stage.texCoord.planes[0] = {0.5f, 0.0f, 0.0f, 0.5f};
        stage.texCoord.planes[1] = {0.0f, -0.5f, 0.0f, 0.5f};
        break;
    case TexCoordSource::EyeLinear: // eye space: x right, y up, in units of the view plane
        stage.texCoord.planes[0] = {0.5f, 0.0f, 0.0f, 0.5f};
        stage.texCoord.planes[1] = {0.0f, -0.5f, 0.0f, 0.5f};
        break;
    case TexCoordSource::ReflectionMap:
    case TexCoordSource::NormalMap: // (s, t) in [-1, 1]: show that square once
        stage.textureMatrix = textureMatrixFrom({0.25f, 0.25f}, {0.5f, 0.5f}, 0.0f); // s / 2 + 1/2
        break;
    default:
        break;
    }
    stage.mode = EnvMode::Modulate;
    Technique technique;
    technique.primary = PrimaryColor::LightingPerPixel;
    technique.material.specular = glm::vec3(0.3f);
    technique.stages = {stage};
    return technique;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("glTexGen modes on a torus, evaluated per vertex and per pixel", "texgraph-texgen");
    program::TechniqueSampleOptions options;
    options.size = "1280x512";
    program::addTechniqueSampleOptions(app, options, "out/texgen.png");

    return program::run(app, argc, argv, [&] {
        const std::pair<TexCoordSource, const char*> sources[] = {
            {TexCoordSource::ObjectLinear, "OBJECT_LINEAR"},
            {TexCoordSource::EyeLinear, "EYE_LINEAR"},
            {TexCoordSource::SphereMap, "SPHERE_MAP"},
            {TexCoordSource::ReflectionMap, "REFLECTION_MAP"},
            {TexCoordSource::NormalMap, "NORMAL_MAP"}};
        const MeshData torus = makeTorus(1.0f, 0.45f, 24, 12);
        std::vector<program::Tile> tiles;
        for (const auto evaluation : {Evaluation::PerVertex, Evaluation::PerPixel})
            for (const auto& [source, name] : sources) {
                const std::string label =
                    std::string(name) + (evaluation == Evaluation::PerVertex ? " per vertex" : " per pixel");
                auto technique = texgenTechnique(source, evaluation);
                technique.name = label;
                tiles.push_back({.label = label, .technique = technique, .mesh = torus});
            }
        program::renderSheet(options, tiles, 5);
        std::cout << "texgraph-texgen: wrote " << options.out
                  << ": columns OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP, "
                  << "REFLECTION_MAP, NORMAL_MAP; top row per vertex, bottom row per pixel\n";
    });
}
