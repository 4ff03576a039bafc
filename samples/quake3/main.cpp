// texgraph-quake3: a Quake III-style material as one technique of six stages and one extra pass (bricks, a
// light map on UV1, specular = gloss map x constant added, a small emissive glow added, fog interpolated
// towards a constant colour by a texture's alpha, a screen flash added), rendered on the quad in both forms
// side by side: MULTITEXTURE (left), MULTIPASS through the --intermediate precision (middle, default RGBA8 as
// the hardware of the day) and their difference x16 (right). Prints both plans and the largest difference.
#include "caption.hpp"
#include "quake3_material.hpp"
#include "technique_sample.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
    using namespace texgraph;
    CLI::App app("A Quake III-style many-stage material in both forms, with their difference",
                 "texgraph-quake3");
    program::TechniqueSampleOptions options;
    options.size = "1536x512";
    options.intermediate = "rgba8";
    program::addTechniqueSampleOptions(app, options, "out/quake3.png");

    return program::run(app, argc, argv, [&] {
        unsigned width = 0, height = 0;
        if (std::sscanf(options.size.c_str(), "%ux%u", &width, &height) != 2 || width < 3)
            throw Error("--size: expected WxH, got \"" + options.size + "\"");
        const std::uint32_t tile = std::min(width / 3, height); // square tiles: the quad fills each
        const IntermediatePrecision intermediate = *intermediateFromName(options.intermediate);
        const Technique technique = samples::quake3Material();
        if (options.form != "multitexture")
            std::cout << "texgraph-quake3: draws both forms side by side; --form " << options.form
                      << " only names one\n";

        auto engine = program::createEngine(options.engine);
        const auto& context = engine->context();
        TechniqueRenderer renderer = engine->techniqueRenderer();
        const RenderTarget target(context, {.width = tile, .height = tile, .format = TargetFormat::Rgba32F});
        const GpuMesh quad(context, makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f}));
        const TechniqueDraw draw{.mesh = &quad};
        const TechniqueFrame frame{.camera = Camera::orthographicOverSquare(), .clearColor = {0, 0, 0, 1}};
        std::vector<Image> renders;
        for (const Form form : {Form::MultiTexture, Form::MultiPass}) {
            const Plan plan =
                compile(technique, {.form = form, .intermediate = intermediate}, context.capabilities());
            std::cout << plan.text() << "\n";
            renderer.render(plan, technique, std::span(&draw, 1), frame, target);
            renders.push_back(readback(context, target));
        }

        // The sheet, sRGB-encoded: both renders, then |difference| x 16 of the linear values.
        const int t = static_cast<int>(tile);
        Image sheet(static_cast<int>(width), static_cast<int>(height), 4, ColorSpace::Srgb, Precision::U8);
        std::fill(sheet.pixels.begin(), sheet.pixels.end(), 0.0f);
        double maxDifference = 0.0, sumDifference = 0.0;
        int maxX = 0, maxY = 0;
        for (int y = 0; y < t; ++y)
            for (int x = 0; x < t; ++x) {
                for (int c = 0; c < 4; ++c) {
                    const float a = std::clamp(renders[0].at(x, y, c), 0.0f, 1.0f);
                    const float b = std::clamp(renders[1].at(x, y, c), 0.0f, 1.0f);
                    const double difference = std::abs(static_cast<double>(a) - b);
                    sumDifference += difference;
                    if (difference > maxDifference) {
                        maxDifference = difference;
                        maxX = x, maxY = y;
                    }
                    const bool colour = c < 3;
                    sheet.at(x, y, c) = colour ? linearToSrgb(a) : a;
                    sheet.at(t + x, y, c) = colour ? linearToSrgb(b) : b;
                    sheet.at(2 * t + x, y, c) =
                        colour ? linearToSrgb(std::min(1.0f, 16.0f * static_cast<float>(difference))) : 1;
                }
            }
        char figures[96];
        std::snprintf(figures, sizeof figures, "|difference| x16 (black: equal): max %.1f/255, mean %.2f/255",
                      maxDifference * 255.0, sumDifference / (4.0 * t * t) * 255.0);
        program::drawCaption(sheet, 0, 0, t, t, "Quake III material: multi-texture");
        program::drawCaption(sheet, t, 0, t, t, "multi-pass, " + options.intermediate);
        program::drawCaption(sheet, 2 * t, 0, t, t, figures);
        writeImage(options.out, sheet);
        std::cout << "texgraph-quake3: wrote " << options.out << " (" << tile << "x" << tile
                  << " each: multitexture | multipass " << options.intermediate << " | difference x16)\n"
                  << "max difference multitexture vs multipass " << options.intermediate << ": "
                  << maxDifference * 255.0 << "/255 at (" << maxX << ", " << maxY << "), mean "
                  << sumDifference / (4.0 * t * t) * 255.0 << "/255\n";
    });
}
