// sample_lightmap: the lecture's three ways of applying a light map, from one description (colour bricks on
// UV0, a light map on UV1): --form multitexture (stage 1 MODULATEs in the shader), multipass (the light
// map modulated in the framebuffer, DST_COLOR x ZERO) and prelit (colour x light map baked into one texture
// over UV1 as a preprocess, then one stage). Left: the bricks used once on the wall; right: the bricks tiled
// --tiles times, where pre-lighting is less appealing, and the sample says why (and refuses where the
// texture it would need exceeds the device).
#include "sample_stages.hpp"
#include "technique_sample.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/prelight.hpp"

#include <iostream>

int main(int argc, char** argv) {
    using namespace texgraph;
    CLI::App app("Light maps applied by multi-texture, multi-pass or pre-lighting", "sample_lightmap");
    program::TechniqueSampleOptions options;
    options.size = "1024x512";
    program::addTechniqueSampleOptions(app, options, "out/lightmap.png", {"prelit"});
    int tiles = 4;
    app.add_option("--tiles", tiles, "How many times the bricks repeat on the right-hand wall")
        ->capture_default_str()
        ->check(CLI::Range(1, 64));

    return program::run(app, argc, argv, [&] {
        Technique lightMapped;
        lightMapped.name = "light-mapped wall";
        lightMapped.stages = {
            program::bricksBaseStage({0.72f, 0.36f, 0.22f, 1.0f}, {0.8f, 0.78f, 0.72f, 1.0f}),
            program::noiseLightMapStage()};
        const auto repeats = static_cast<float>(tiles);
        const MeshData walls[] = {makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f}),
                                  makePlane(1.0f, {0.0f, 0.0f}, {repeats, repeats})};
        const bool prelit = options.form == "prelit";
        std::unique_ptr<program::Engine> engine = prelit ? program::createEngine(options.engine) : nullptr;
        std::vector<program::Tile> sheet;
        for (int i = 0; i < 2; ++i) {
            program::Tile tile{.label = i == 0 ? "bricks once" : "bricks tiled", .technique = lightMapped};
            tile.uvMax = {i == 0 ? 1.0f : repeats, i == 0 ? 1.0f : repeats};
            if (prelit) {
                const MeshData* surface[] = {&walls[i]};
                const auto check = checkPrelighting(lightMapped, surface,
                                                    engine->context.capabilities().maxImageDimension2D);
                std::cout << tile.label << ": pre-lighting "
                          << (check.verdict == PrelightCheck::Verdict::Appealing       ? "is appealing"
                              : check.verdict == PrelightCheck::Verdict::LessAppealing ? "is less appealing: "
                                                                                       : "refused: ")
                          << check.reason << "\n";
                if (check.verdict == PrelightCheck::Verdict::Refused) continue;
                // The size that keeps the light map's own detail; the colour's tiled detail is what is lost.
                const Image texture =
                    renderPrelitTexture(engine->context, engine->shaders, lightMapped, walls[i], 256);
                const auto file = std::filesystem::path(options.out).replace_extension("").string() +
                                  "-prelit-" + std::to_string(i) + ".exr";
                writeImage(file, texture);
                tile.technique = prelitTechnique(lightMapped, file);
            }
            sheet.push_back(tile);
        }
        engine.reset();                            // renderSheet makes its own
        if (prelit) options.form = "multitexture"; // the pre-lit technique is one stage
        program::renderSheet(options, sheet, 2);
        std::cout << "sample_lightmap: wrote " << options.out << " (" << (prelit ? "prelit" : options.form)
                  << ")\n";
    });
}
