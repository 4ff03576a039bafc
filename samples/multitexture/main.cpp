// sample_multitexture: a technique on the quad, in the form --form asks for, and its plan printed. The
// technique is --graph FILE.json (file textures relative to the JSON file's folder) or, by default, the
// light-map idea: a brick colour texture on UV0 (REPLACE) times a value-noise light map on UV1 (LUMINANCE,
// linear, MODULATE) on two texture units. Several --graph files render as a grid of tiles in one run. A
// missing or malformed file is an error naming it (exit 1).
#include "sample_stages.hpp"
#include "technique_sample.hpp"
#include "texgraph/technique_json.hpp"

#include <iostream>

#include "texgraph/combine_table.hpp"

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

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Render one technique (a JSON file, or a built-in light-mapped wall) on a quad",
                 "sample_multitexture");
    program::TechniqueSampleOptions options;
    std::vector<std::string> graphs;
    app.add_option("--graph", graphs,
                   "Technique file (.json); several: one tile each, in a grid. Default: colour x light map");
    program::addTechniqueSampleOptions(app, options, "out/multitexture.png");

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
        int columns = 1;
        while (columns * columns < static_cast<int>(tiles.size()))
            ++columns;
        const auto result = program::renderSheet(options, tiles, columns, baseDir);
        for (const auto& plan : result.plans)
            std::cout << plan;
        std::cout << "sample_multitexture: wrote " << options.out << " (" << tiles.size() << " technique"
                  << (tiles.size() == 1 ? "" : "s") << ", " << options.form << ")\n";
    });
}
