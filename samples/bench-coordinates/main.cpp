// texgraph-bench-coordinates: texture coordinates far from the origin, with and without rebasing
// (coordinate_rebase.hpp). A checker of 8-texel squares magnified 4x on a square whose UVs start at each
// --offsets value, under REPEAT and MIRRORED_REPEAT: the GPU time at --size (median of --frames frames; the
// rebased draw costs nothing more, the shift is done once on the CPU) and the error against the same square
// at offset 0 (or 1, MIRRORED_REPEAT's odd offsets), max and RMS in 1/255. --json writes the ledger.
#include "bench_support.hpp"
#include "program.hpp"
#include "texgraph/coordinate_rebase.hpp"
#include "texgraph/gpu/technique_renderer.hpp"

#include <cmath>
#include <cstdio>

using namespace texgraph;

namespace {

Technique checkerTechnique(Wrap wrap) {
    Stage stage;
    stage.texture = {.kind = TextureSource::Kind::Procedural,
                     .procedural = {.kind = ProceduralKind::Checker, .size = 256, .cells = 32},
                     .colorSpace = ColorSpace::Linear,
                     .mipmaps = false};
    stage.sampler = SamplerDesc::bilinear(wrap);
    stage.mode = EnvMode::Replace;
    return {.name = "offset checker", .stages = {stage}};
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Texture coordinates far from the origin: error and time with and without rebasing",
                 "texgraph-bench-coordinates");
    std::string size = "256x256";
    std::vector<double> offsets{0, 1, 256, 4096, 65536, 1e5};
    program::BenchOptions bench;
    app.add_option("--size", size, "Render size WxH (timed and compared)")
        ->capture_default_str()
        ->check(program::sizeCheck());
    app.add_option("--offsets", offsets, "Where the square's UVs start")->capture_default_str();
    program::addBenchOptions(app, bench);

    return program::run(app, argc, argv, [&] {
        const auto [width, height] = program::parseSize(size);
        auto engine = program::createEngine(bench.engine);
        const auto& context = engine->context();
        TechniqueRenderer renderer = engine->techniqueRenderer();
        const RenderTarget target(context,
                                  {.width = width, .height = height, .format = TargetFormat::Rgba32F});
        const Camera camera = Camera::orthographicOverSquare();

        auto measure = [&](Wrap wrap, double offset, bool rebase, program::FrameTimes* times) {
            const auto start = static_cast<float>(offset);
            RebasedDraw draw{
                .technique = checkerTechnique(wrap),
                .mesh = makePlane(1.0f, {start + 0.25f, start + 0.25f}, {start + 0.5f, start + 0.5f}),
                .rebase = {}};
            if (rebase) draw = rebaseCoordinates(draw.technique, draw.mesh);
            const GpuMesh mesh(context, draw.mesh);
            const Plan plan = compile(draw.technique, {}, context.capabilities());
            const TechniqueDraw drawn{.mesh = &mesh};
            auto render = [&](GpuTimer* timer) {
                renderer.render(plan, draw.technique, std::span(&drawn, 1), {.camera = camera}, target,
                                timer);
            };
            if (times)
                *times =
                    program::timeFrames(context, 1, bench.frames, [&](GpuTimer& timer) { render(&timer); });
            render(nullptr);
            return readback(context, target);
        };

        std::printf(
            "texgraph-bench-coordinates on %s: a checker of 8-texel squares magnified 4x at %s, GPU time "
            "median of %d frames; error against offset 0 (or 1), in 1/255\n\n",
            context.capabilities().deviceName.c_str(), size.c_str(), bench.frames);
        std::printf("%-16s %10s %-8s %9s %9s %9s\n", "wrap", "offset", "rebase", "gpu ms", "max", "rms");
        nlohmann::json results = nlohmann::json::array();
        for (const Wrap wrap : {Wrap::Repeat, Wrap::MirroredRepeat}) {
            const Image atZero = measure(wrap, 0.0, false, nullptr),
                        atOne = measure(wrap, 1.0, false, nullptr);
            for (const double offset : offsets)
                for (const bool rebase : {false, true}) {
                    program::FrameTimes times;
                    const Image image = measure(wrap, offset, rebase, &times);
                    const Image& expected = std::fmod(offset, 2.0) == 0.0 ? atZero : atOne;
                    const program::ErrorStats error = program::compareImages(image, expected, 4);
                    const char* wrapName = wrap == Wrap::Repeat ? "REPEAT" : "MIRRORED_REPEAT";
                    std::printf("%-16s %10.0f %-8s %9.3f %9.2f %9.3f\n", wrapName, offset,
                                rebase ? "yes" : "no", times.medianMs, error.max255, error.rms255);
                    nlohmann::json entry = program::ledgerEntry("large_coordinates", "multitexture",
                                                                std::nullopt, 1, times, error);
                    entry["knob"] = "rebasing";
                    entry["wrap"] = wrapName;
                    entry["offset"] = offset;
                    entry["rebased"] = rebase;
                    results.push_back(entry);
                }
        }
        if (!bench.json.empty()) {
            program::writeLedger(bench.json, {{"device", context.capabilities().deviceName},
                                              {"size", size},
                                              {"frames", bench.frames},
                                              {"note", "error against the square at offset 0 (or 1), 1/255"},
                                              {"results", results}});
            std::printf("wrote %s\n", bench.json.c_str());
        }
    });
}
