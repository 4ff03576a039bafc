// texgraph-gloss: gloss mapping, the lecture's "control the specular component of the lighting equation". A
// worn tile floor and rusty steel panels, each with the same specular term everywhere (left) and scaled
// per texel by a gloss map (right), tilted so that the light glints off them: the worn patches and the rust
// stay dull. One description per material: --form multipass adds the specular pass in the framebuffer.
#include "gloss_material.hpp"
#include "technique_sample.hpp"

#include <iostream>

int main(int argc, char** argv) {
    using namespace texgraph;
    CLI::App app("Gloss maps: the specular term scaled per texel", "texgraph-gloss");
    program::TechniqueSampleOptions options;
    options.size = "1024x512";
    program::addTechniqueSampleOptions(app, options, "out/gloss.png");

    return program::run(app, argc, argv, [&] {
        const MeshData square = samples::tiltedSquare(samples::glintNormal());
        std::vector<program::Tile> tiles;
        for (const auto& [look, name] : {std::pair{samples::wornTiles(), "worn tiles"},
                                         std::pair{samples::rustySteel(), "rusty steel panels"}})
            for (bool mapped : {false, true}) {
                Technique technique = samples::glossTechnique(look, mapped);
                const std::string label = std::string(name) + (mapped ? ", gloss mapped" : ", uniform gloss");
                technique.name = label;
                tiles.push_back({.label = label, .technique = technique, .mesh = square});
            }
        program::renderSheet(options, tiles, 4);
        std::cout << "texgraph-gloss: wrote " << options.out
                  << ": worn tiles and rusty steel panels, each uniform gloss then gloss mapped\n";
    });
}
