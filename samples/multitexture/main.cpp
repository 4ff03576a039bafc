// texgraph-multitexture: a technique drawn as a user sets it up, in the form --form asks for, and its plan
// printed. The technique is --graph FILE.json (file textures relative to the JSON file's folder) or, by
// default, the light-map idea: a brick colour texture on UV0 (REPLACE) times a value-noise light map on UV1
// (LUMINANCE, linear, MODULATE) on two texture units. Several --graph files render as a grid of tiles in one
// run. --geometry quad|sphere|torus, --eye and --look-at (the camera for a mesh), --light and --ambient (for
// techniques without a light of their own) and --target srgb|unorm set up the scene. A missing or malformed
// file is an error naming it (exit 1).
#include "sample_stages.hpp"
#include "technique_sample.hpp"
#include "texgraph/combine_table.hpp"
#include "texgraph/technique_json.hpp"

#include <iostream>
#include <optional>

namespace {

using namespace texgraph;

Technique lightMapped() {
    Technique technique;
    technique.name = "colour x light map";
    const Stage colour = program::bricksBaseStage({0.75f, 0.32f, 0.2f, 1.0f}, {0.8f, 0.78f, 0.72f, 1.0f});
    const Stage lightMap = program::noiseLightMapStage();
    technique.stages = {colour, lightMap};
    return technique;
}

// The main chain and every extra pass's chain.
std::vector<std::vector<Stage>*> stageLists(Technique& technique) {
    std::vector<std::vector<Stage>*> lists{&technique.stages};
    for (auto& pass : technique.passes)
        lists.push_back(&pass.stages);
    return lists;
}

// The mesh of --geometry, with the surface derivatives bump mapping reads; none for the quad.
std::optional<MeshData> geometryMesh(const std::string& geometry) {
    if (geometry == "quad") return std::nullopt;
    MeshData mesh = geometry == "sphere" ? makeUvSphere(1.0f, 48, 24) : makeTorus(1.0f, 0.4f, 64, 32);
    computeSurfaceDerivatives(mesh);
    return mesh;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Render one technique (a JSON file, or a built-in light-mapped wall) on a quad",
                 "texgraph-multitexture");
    program::TechniqueSampleOptions options;
    std::vector<std::string> graphs;
    app.add_option("--graph", graphs,
                   "Technique file (.json); several: one tile each, in a grid. Default: colour x light map");
    program::addTechniqueSampleOptions(app, options, "out/multitexture.png");
    program::addLightAndTargetOptions(app, options);
    std::string geometry = "quad";
    app.add_option("--geometry", geometry, "quad (orthographic, uv 0..1 over the image), sphere or torus")
        ->capture_default_str()
        ->check(CLI::IsMember({"quad", "sphere", "torus"}));
    std::vector<float> eye{0.0f, -4.0f, 2.0f}, lookAt{0.0f, 0.0f, 0.0f};
    app.add_option("--eye", eye, "Camera position X,Y,Z for a sphere or torus (z is up)")
        ->delimiter(',')
        ->expected(3)
        ->capture_default_str();
    app.add_option("--look-at", lookAt, "Point the camera looks at X,Y,Z")->delimiter(',')->expected(3);

    return program::run(app, argc, argv, [&] {
        // File textures are relative to their JSON file's folder: the first file's folder is the sheet's
        // baseDir, and the relative paths of files in other folders are made absolute.
        const std::filesystem::path baseDir =
            graphs.empty() ? std::filesystem::path() : std::filesystem::path(graphs[0]).parent_path();
        std::vector<program::Tile> tiles;
        for (const auto& graph : graphs) {
            Technique technique = readTechniqueFile(graph);
            const auto folder = std::filesystem::path(graph).parent_path();
            if (folder != baseDir)
                for (auto* stages : stageLists(technique))
                    for (auto& stage : *stages)
                        if (stage.texture.kind == TextureSource::Kind::File)
                            stage.texture.path =
                                std::filesystem::absolute(folder / stage.texture.path).string();
            // A graph given by the user must be renderable as written: an undefined combination is an error
            // (exit 1) naming the stage, not a marked tile.
            for (auto* stages : stageLists(technique))
                for (std::size_t i = 0; i < stages->size(); ++i)
                    try {
                        effectiveCombine((*stages)[i], static_cast<int>(i));
                    } catch (const Error& e) {
                        throw Error(graph + ": " + e.what());
                    }
            tiles.push_back({.label = graph, .technique = technique});
        }
        if (graphs.empty())
            tiles.push_back({.label = "built-in colour x light map", .technique = lightMapped()});
        for (auto& tile : tiles) {
            tile.mesh = geometryMesh(geometry);
            tile.camera =
                Camera{.eye = {eye[0], eye[1], eye[2]}, .target = {lookAt[0], lookAt[1], lookAt[2]}};
        }
        int columns = 1;
        while (columns * columns < static_cast<int>(tiles.size()))
            ++columns;
        const auto result = program::renderSheet(options, tiles, columns, baseDir);
        for (const auto& plan : result.plans)
            std::cout << plan;
        std::cout << "texgraph-multitexture: wrote " << options.out << " (" << tiles.size() << " technique"
                  << (tiles.size() == 1 ? "" : "s") << ", " << options.form << ")\n";
    });
}
