// texgraph-demo: the contact sheet of everything texgraph draws. On top, the built-in scene (procedural
// checker, bricks and noise on spheres, a floor and a wall; several wrap modes and filters); below, one tile
// per technique sample in two rows (env modes, combine, wrap, texgen, multi-texture, A*B + C*D, Quake III
// material, gloss, alpha test, bump, displacement, the four environment maps).
// Prints what it drew and the GPU and wall-clock time.
#include "caption.hpp"
#include "demo_tiles.hpp"
#include "program.hpp"
#include "technique_sample.hpp"
#include "texgraph/gpu/demo_scene.hpp"
#include "texgraph/gpu/gpu_timer.hpp"
#include "texgraph/image_io.hpp"

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app("Render texgraph's demo contact sheet", "texgraph-demo");
    std::string out = "out/demo.png";
    std::string size = "1024x768";
    std::uint32_t samples = 4;
    texgraph::program::EngineFlags engineFlags;
    app.add_option("--out", out, "Output image (.png or .exr)")->capture_default_str();
    app.add_option("--size", size, "Image size WxH, each side at least 64")
        ->capture_default_str()
        ->check(texgraph::program::sizeCheck(64));
    app.add_option("--samples", samples, "MSAA samples of the scene (1 or 4)")
        ->capture_default_str()
        ->check(CLI::IsMember({1u, 4u}));
    texgraph::program::addEngineFlags(app, engineFlags);

    return texgraph::program::run(app, argc, argv, [&] {
        using namespace texgraph;
        const auto [width, height] = program::parseSize(size, "--size", 64);
        const WallClock clock;
        auto engine = program::createEngine(engineFlags);
        // The scene takes three quarters of the height, the technique tiles the strip below.
        const std::uint32_t sceneHeight = height * 3 / 4, stripHeight = height - sceneHeight;
        const auto scene =
            renderDemoScene(*engine, {.width = width, .height = sceneHeight, .samples = samples});
        const auto tiles = demo::techniqueTiles();
        program::SheetResult result;
        // Two rows of tiles.
        const int columns = static_cast<int>((tiles.size() + 1) / 2);
        const Image strip =
            program::renderTiles(*engine, tiles, columns, width, stripHeight, Form::MultiTexture,
                                 IntermediatePrecision::Rgba16F, {}, result);
        Image sheet(static_cast<int>(width), static_cast<int>(height), 4, ColorSpace::Srgb, Precision::U8);
        std::copy(scene.image.pixels.begin(), scene.image.pixels.end(), sheet.pixels.begin());
        std::copy(strip.pixels.begin(), strip.pixels.end(),
                  sheet.pixels.begin() + static_cast<long>(scene.image.pixels.size()));
        program::drawCaption(
            sheet, 0, 0, static_cast<int>(width), static_cast<int>(sceneHeight),
            "Built-in scene, 4x MSAA: floor bricks REPEAT, trilinear, 8x anisotropic; left checker "
            "NEAREST; right noise MIRRORED_REPEAT; wall checker CLAMP_TO_BORDER");
        writeImage(out, sheet);
        std::cout << "texgraph-demo: wrote " << out << " (" << width << "x" << height << ") on "
                  << engine->context().capabilities().deviceName << ": scene pass " << scene.gpuMilliseconds
                  << " ms GPU, " << clock.elapsedMs() << " ms in all; tiles, left to right:\n";
        for (const auto& tile : tiles)
            std::cout << "  " << tile.label << "\n";
    });
}
