// texgraph-lightmap: the lecture's three ways of applying a light map, from one description (colour bricks on
// UV0, a light map on UV1): --form multitexture (stage 1 MODULATEs in the shader), multipass (the light
// map modulated in the framebuffer, DST_COLOR x ZERO) and prelit (colour x light map baked into one texture
// over UV1 as a preprocess, then one stage). Without --bake, a procedural light map on two walls: left, the
// bricks used once; right, the bricks tiled --tiles times, where pre-lighting is less appealing, and the
// sample says why (and refuses where the texture it would need exceeds the device). With --bake, the
// built-in room is baked first (texgraph-bake's charts, packing and ray-cast shadows) and drawn with its own
// light map, which is written next to --out.
#include "baked_room.hpp"
#include "sample_stages.hpp"
#include "technique_sample.hpp"
#include "texgraph/gpu/prelight_render.hpp"
#include "texgraph/image_io.hpp"

#include <iostream>

using namespace texgraph;

namespace {

// Replaces the tile's technique by its pre-lit form over `drawn`'s UV1, or drops the tile (returns false)
// when refused. `surfaces` are the surfaces that use the colour texture, as the check needs to see them.
bool prelight(Engine& engine, program::Tile& tile, std::span<const MeshData* const> surfaces,
              const MeshData& drawn, std::uint32_t size, const std::string& file) {
    const auto check =
        checkPrelighting(tile.technique, surfaces, engine.context().capabilities().maxImageDimension2D);
    std::cout << tile.label << ": pre-lighting "
              << (check.verdict == PrelightCheck::Verdict::Appealing       ? "is appealing"
                  : check.verdict == PrelightCheck::Verdict::LessAppealing ? "is less appealing: "
                                                                           : "refused: ")
              << check.reason << "\n";
    if (check.verdict == PrelightCheck::Verdict::Refused) return false;
    writeImage(file, renderPrelitTexture(engine, tile.technique, drawn, size));
    tile.technique = prelitTechnique(tile.technique, file);
    return true;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Light maps applied by multi-texture, multi-pass or pre-lighting", "texgraph-lightmap");
    program::TechniqueSampleOptions options;
    options.size = "1024x512";
    program::addTechniqueSampleOptions(app, options, "out/lightmap.png", {"prelit"});
    int tiles = 4;
    bool bake = false;
    double texelsPerUnit = 16.0;
    app.add_option("--tiles", tiles, "How many times the bricks repeat on the right-hand wall")
        ->capture_default_str()
        ->check(CLI::Range(1, 64));
    app.add_flag("--bake", bake, "Bake the built-in room's light map and draw the room with it");
    app.add_option("--texels-per-unit", texelsPerUnit, "With --bake: light-map texels per metre")
        ->capture_default_str()
        ->check(CLI::Range(0.5, 128.0));

    return program::run(app, argc, argv, [&] {
        const bool prelit = options.form == "prelit";
        const std::string stem = std::filesystem::path(options.out).replace_extension("").string();
        std::unique_ptr<Engine> engine = prelit ? program::createEngine(options.engine) : nullptr;
        std::vector<program::Tile> sheet;
        if (bake) {
            // The 95th percentile of the texels maps to 1: the lit patches under the lights may saturate.
            const auto room = program::bakeRoom(texelsPerUnit, stem + "-bake", 0.95);
            const auto& stats = room.bake.stats;
            std::cout << "baked the room at " << texelsPerUnit << " texels/m into a "
                      << room.bake.atlases[0].size() << "^2 atlas in " << room.bakeSeconds
                      << " s: " << stats.coveredTexels << " texels lit, " << stats.dilatedTexels
                      << " dilated, " << stats.shadowRays << " shadow rays; exposure " << room.exposure
                      << "; wrote " << room.lightMapFile.string() << "\n";
            program::Tile tile{.label = "baked room",
                               .technique = program::bakedRoomTechnique(room),
                               .mesh = room.merged,
                               .camera = program::roomCamera()};
            // The room's surfaces share the bricks: the check sees each; the one atlas is pre-lit at once.
            std::vector<const MeshData*> surfaces;
            for (const auto& mesh : room.bake.meshes)
                surfaces.push_back(&mesh.geometry);
            if (!prelit ||
                prelight(*engine, tile, surfaces, room.merged,
                         static_cast<std::uint32_t>(room.bake.atlases[0].size()), stem + "-prelit-room.exr"))
                sheet.push_back(tile);
        } else {
            Technique lightMapped;
            lightMapped.name = "light-mapped wall";
            lightMapped.stages = {
                program::bricksBaseStage({0.72f, 0.36f, 0.22f, 1.0f}, {0.8f, 0.78f, 0.72f, 1.0f}),
                program::noiseLightMapStage()};
            const auto repeats = static_cast<float>(tiles);
            const MeshData walls[] = {makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f}),
                                      makePlane(1.0f, {0.0f, 0.0f}, {repeats, repeats})};
            for (int i = 0; i < 2; ++i) {
                program::Tile tile{.label = i == 0 ? "bricks once" : "bricks tiled",
                                   .technique = lightMapped};
                tile.uvMax = {i == 0 ? 1.0f : repeats, i == 0 ? 1.0f : repeats};
                // The size that keeps the light map's own detail; the colour's tiled detail is what is lost.
                const MeshData* wall[] = {&walls[i]};
                if (!prelit || prelight(*engine, tile, wall, walls[i], 256,
                                        stem + "-prelit-" + std::to_string(i) + ".exr"))
                    sheet.push_back(tile);
            }
        }
        engine.reset();                            // renderSheet makes its own
        if (prelit) options.form = "multitexture"; // the pre-lit technique is one stage
        program::renderSheet(options, sheet, bake ? 1 : 2);
        std::cout << "texgraph-lightmap: wrote " << options.out << " (" << (prelit ? "prelit" : options.form)
                  << ")\n";
    });
}
