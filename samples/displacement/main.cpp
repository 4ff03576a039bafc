// texgraph-displacement: the lecture's displacement mapping ("actually go and modify the surface geometry,
// and re-calculate the normals") against bump mapping on the same torus and the same height: left, bump
// mapping (a precomputed slope map: lighting only); middle, displacement at --level N, by the tessellation
// shaders (--displacement tessellation: the technique's own displacement, every triangle cut on the GPU)
// or on the CPU (--displacement cpu: displaceMesh pre-tessellates the mesh); either way each new vertex moves
// along its normal and its normal is recomputed; right, their silhouettes: white where both cover the pixel,
// red where only the displaced torus does (the bumps the outline gains), blue where only the bump-mapped one
// does.
#include "../bump/bump_material.hpp"
#include "technique_sample.hpp"
#include "texgraph/displacement.hpp"
#include "texgraph/image_io.hpp"

#include <iostream>

using namespace texgraph;

namespace {

// Whether a pixel of a tile differs from the sheet's background colour.
bool covered(const Image& sheet, int x, int y) {
    // renderTiles clears every tile to (0.12, 0.12, 0.14), sRGB-encoded into the sheet.
    const float background[3] = {linearToSrgb(0.12f), linearToSrgb(0.12f), linearToSrgb(0.14f)};
    for (int c = 0; c < 3; ++c)
        if (std::abs(sheet.at(x, y, c) - background[c]) > 1.5f / 255.0f) return true;
    return false;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Displacement mapping against bump mapping on a torus", "texgraph-displacement");
    program::TechniqueSampleOptions options;
    options.size = "768x256";
    program::addTechniqueSampleOptions(app, options, "out/displacement.png");
    std::string form = "tessellation";
    int level = 8;
    float scale = 0.08f;
    app.add_option("--displacement", form,
                   "How the mesh is displaced: tessellation (shaders) or cpu (pre-tessellation)")
        ->capture_default_str()
        ->check(CLI::IsMember({"tessellation", "cpu"}));
    app.add_option("--level", level, "Tessellation level: each triangle becomes level x level")
        ->capture_default_str()
        ->check(CLI::Range(1, 64));
    app.add_option("--scale", scale, "Height in world units (the tube's radius is 0.5)")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 0.5f));

    return program::run(app, argc, argv, [&] {
        const auto [width, height] = program::parseSize(options.size);
        if (width < 3) throw Error("--size: the width must hold three tiles, got " + options.size);
        const MeshData torus = makeTorus(1.2f, 0.5f, 48, 24);
        const Technique bumped =
            samples::bumpedBricks(BumpVariant::Precomputed, BumpStorage::Rg16F, scale, 8);
        Technique flat = bumped;
        flat.bump.variant = BumpVariant::None; // the displaced geometry carries the bumps itself
        MeshData displaced = torus;
        if (form == "tessellation") {
            flat.displacement = {.tessellationLevel = level,
                                 .height = bumped.bump.height,
                                 .sampler = bumped.bump.sampler,
                                 .scale = scale};
        } else {
            const HeightFunction sine = heightFunctionOf(bumped.bump.height, bumped.bump.sampler);
            displaced = displaceMesh(torus, sine, {.level = level, .scale = scale});
        }
        std::cout << "displaced " << torus.indices.size() / 3 << " triangles at level " << level << " by "
                  << (form == "tessellation" ? "the tessellation shaders" : "the CPU: ")
                  << (form == "cpu" ? std::to_string(displaced.indices.size() / 3) + " triangles drawn" : "")
                  << "\n";

        auto engine = program::createEngine(options.engine);
        program::SheetResult result;
        const std::vector<program::Tile> tiles{{.label = "bump", .technique = bumped, .mesh = torus},
                                               {.label = "displaced", .technique = flat, .mesh = displaced}};
        Image sheet = program::renderTiles(*engine, tiles, 3, width, height, *formFromName(options.form),
                                           *intermediateFromName(options.intermediate), {}, result);
        const int tile = static_cast<int>(width / 3);
        std::size_t onlyDisplaced = 0, onlyBumped = 0;
        for (int y = 0; y < static_cast<int>(height); ++y)
            for (int x = 0; x < tile; ++x) {
                const bool bump = covered(sheet, x, y), displacedCovers = covered(sheet, tile + x, y);
                onlyDisplaced += displacedCovers && !bump;
                onlyBumped += bump && !displacedCovers;
                const float r = displacedCovers ? 1.0f : 0.0f, b = bump ? 1.0f : 0.0f,
                            g = bump && displacedCovers;
                sheet.at(2 * tile + x, y, 0) = r;
                sheet.at(2 * tile + x, y, 1) = g;
                sheet.at(2 * tile + x, y, 2) = bump && displacedCovers ? 1.0f : b * (1.0f - r);
                sheet.at(2 * tile + x, y, 3) = 1.0f;
            }
        writeImage(options.out, sheet);
        std::cout << "silhouettes: " << onlyDisplaced << " pixels covered only by the displaced torus, "
                  << onlyBumped << " only by the bump-mapped one\n"
                  << "texgraph-displacement: wrote " << options.out << " (" << options.size
                  << "): bump | displaced | silhouettes\n";
    });
}
