// texgraph-demo: renders the built-in scene (procedural checker, bricks and noise on spheres, a floor and a
// wall; several wrap modes and filters) to a PNG, and prints the GPU and wall-clock time it took.
#include "program.hpp"
#include "texgraph/demo_scene.hpp"
#include "texgraph/gpu_timer.hpp"
#include "texgraph/image_io.hpp"

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app("Render texgraph's built-in demo scene", "texgraph-demo");
    std::string out = "out/demo.png";
    std::uint32_t width = 1024, height = 768, samples = 4;
    texgraph::program::EngineOptions engineOptions;
    app.add_option("--out", out, "Output image (.png or .exr)")->capture_default_str();
    app.add_option("--width", width, "Image width")->capture_default_str()->check(CLI::Range(1u, 16384u));
    app.add_option("--height", height, "Image height")->capture_default_str()->check(CLI::Range(1u, 16384u));
    app.add_option("--samples", samples, "MSAA samples (1 or 4)")
        ->capture_default_str()
        ->check(CLI::IsMember({1u, 4u}));
    texgraph::program::addEngineOptions(app, engineOptions);

    return texgraph::program::run(app, argc, argv, [&] {
        const texgraph::WallClock clock;
        auto engine = texgraph::program::createEngine(engineOptions);
        const auto result = texgraph::renderDemoScene(engine->context, engine->shaders,
                                                      {.width = width, .height = height, .samples = samples},
                                                      engine->pipelineCache.get());
        texgraph::writeImage(out, result.image);
        std::cout << "texgraph-demo: wrote " << out << " (" << width << "x" << height << ", " << samples
                  << "x MSAA) on " << engine->context.capabilities().deviceName << ": scene pass "
                  << result.gpuMilliseconds << " ms GPU, " << clock.elapsedMs() << " ms in all\n";
    });
}
