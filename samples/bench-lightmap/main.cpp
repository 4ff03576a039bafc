// texgraph-bench-lightmap: what a light map costs and how much error it adds, measured in one run.
// Resolution: the built-in room baked at each --resolutions value (texels per metre); for each, the bake's
// time, the floor seen from straight above with the light map (multi-texture, RGBA32F target), its GPU time,
// and its error against per-pixel lighting (SurfaceIrradiance at every pixel's floor point: the same lights
// and ray-cast shadows, evaluated where the pixel is instead of at texel centres), in 1/255 of the floor's
// brightest irradiance. Per-pixel lighting itself is timed too: on the CPU, as the baker computes it.
// Forms: the room with bricks on UV0 and its light map on UV1 from a perspective camera, as multi-texture,
// multi-pass at each intermediate and pre-lit at two texture sizes: GPU time, the pre-lit preprocess time,
// and the error against the CPU mesh reference of the two-stage technique. --json writes the ledger.
#include "baked_room.hpp"
#include "bench_support.hpp"
#include "program.hpp"
#include "texgraph/gpu/prelight_render.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/lightmap_irradiance.hpp"
#include "texgraph/reference_mesh.hpp"

#include <cstdio>
#include <iostream>
#include <unistd.h>

using namespace texgraph;

namespace {

// The floor (x and z in [-4, 4], y = 0) exactly filling a square target, seen from above.
const Camera kFloorCamera{
    .eye = {0, 10, 0}, .target = {0, 0, 0}, .up = {0, 0, -1}, .orthographicHalfHeight = 4};

// The floor point at the centre of each pixel, and the irradiance there.
Image perPixelFloorIrradiance(const lightmap::SurfaceIrradiance& lighting, std::uint32_t size) {
    const glm::dmat4 toWorld = glm::inverse(glm::dmat4(kFloorCamera.viewProjection(1.0f)));
    Image image(static_cast<int>(size), static_cast<int>(size), 4, ColorSpace::Linear, Precision::F32);
    const glm::dvec3 up(0.0, 1.0, 0.0);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            // Rows run down the image: the top row is NDC y = +1 (the engine's upright convention).
            const glm::dvec4 ndc(2.0 * (x + 0.5) / size - 1.0, 1.0 - 2.0 * (y + 0.5) / size, 0.5, 1.0);
            const glm::dvec4 world = toWorld * ndc;
            const glm::dvec3 point(world.x / world.w, 0.0, world.z / world.w);
            const glm::dvec3 e = lighting.at(point, up, up);
            for (int c = 0; c < 3; ++c)
                image.at(x, y, c) = static_cast<float>(e[c]);
            image.at(x, y, 3) = 1.0f;
        }
    return image;
}

double brightest(const Image& image) {
    double most = 0.0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c)
                most = std::max(most, static_cast<double>(image.at(x, y, c)));
    return most;
}

// Removes the light maps and pre-lit textures this run wrote, however it ends.
struct ScratchFolder {
    std::filesystem::path path;
    ScratchFolder()
        : path(std::filesystem::temp_directory_path() /
               ("texgraph-bench-lightmap-" + std::to_string(getpid()))) {
        std::filesystem::create_directories(path);
    }
    ~ScratchFolder() {
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
    }
};

void printRow(const std::string& what, const std::string& setting, double ms, const program::ErrorStats& e,
              const std::string& extra = {}) {
    std::printf("%-22s %-18s %10.3f %9.2f %9.3f %9.3f  %s\n", what.c_str(), setting.c_str(), ms, e.max255,
                e.mean255, e.rms255, extra.c_str());
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Light-map resolution and application forms: time and error", "texgraph-bench-lightmap");
    std::vector<double> resolutions{2, 4, 8, 16, 32};
    std::string floorSize = "512x512", roomSize = "768x512", errorSize = "384x256";
    double formsResolution = 16;
    program::BenchOptions bench;
    app.add_option("--resolutions", resolutions, "Light-map texels per metre to measure")
        ->delimiter(',')
        ->capture_default_str()
        ->check(CLI::Range(0.25, 128.0));
    app.add_option("--floor-size", floorSize, "Floor render (timed and compared), WxH with W = H")
        ->capture_default_str()
        ->check(program::sizeCheck());
    app.add_option("--forms-resolution", formsResolution, "Texels per metre of the room in the forms part")
        ->capture_default_str()
        ->check(CLI::Range(0.25, 128.0));
    app.add_option("--room-size", roomSize, "Timed room render, WxH")
        ->capture_default_str()
        ->check(program::sizeCheck());
    app.add_option("--error-size", errorSize, "Room render compared with the CPU reference, WxH")
        ->capture_default_str()
        ->check(program::sizeCheck());
    program::addBenchOptions(app, bench);

    return program::run(app, argc, argv, [&] {
        const auto [floorWidth, floorHeight] = program::parseSize(floorSize, "--floor-size");
        if (floorWidth != floorHeight)
            throw CLI::ValidationError("--floor-size", "must be square, got " + floorSize);
        const auto [roomWidth, roomHeight] = program::parseSize(roomSize, "--room-size");
        const auto [errorWidth, errorHeight] = program::parseSize(errorSize, "--error-size");
        auto engine = program::createEngine(bench.engine);
        const auto& context = engine->context();
        TechniqueRenderer renderer = engine->techniqueRenderer();
        const ScratchFolder scratch;
        nlohmann::json results = nlohmann::json::array();

        std::printf(
            "texgraph-bench-lightmap on %s: GPU time median of %d frames after five warm-up frames; error in "
            "1/255 (max, mean, RMS)\n\n",
            context.capabilities().deviceName.c_str(), bench.frames);
        std::printf("%-22s %-18s %10s %9s %9s %9s\n", "measure", "setting", "ms", "max", "mean", "rms");

        // ---- Resolution: the floor's light map against per-pixel lighting ----
        const auto room = lightmap::builtinScene("room");
        const lightmap::SurfaceIrradiance lighting(room);
        Image perPixel;
        const auto perPixelTimes =
            program::timeWallClock(1, [&] { perPixel = perPixelFloorIrradiance(lighting, floorWidth); });
        const double floorPeak = brightest(perPixel);
        printRow("per-pixel lighting", "CPU, 1 ray/light", perPixelTimes.medianMs, {},
                 "(the reference; " + std::to_string(floorWidth) + "^2 pixels)");
        nlohmann::json perPixelEntry =
            program::ledgerEntry("lightmap_resolution", "per_pixel_cpu", std::nullopt, 0, perPixelTimes, {});
        perPixelEntry["knob"] = "texels_per_unit";
        perPixelEntry["texels_per_unit"] = nullptr;
        perPixelEntry["time_source"] = "wall clock, CPU";
        results.push_back(perPixelEntry);
        const RenderTarget floorTarget(
            context, {.width = floorWidth, .height = floorHeight, .format = TargetFormat::Rgba32F});
        for (const double texelsPerUnit : resolutions) {
            const auto baked = program::bakeRoom(texelsPerUnit, scratch.path);
            Technique floorOnly{.name = "lightmap_floor",
                                .stages = {program::bakedLightMapStage(baked.lightMapFile)}};
            floorOnly.stages[0].mode = EnvMode::Replace;
            const GpuMesh floorMesh(context, baked.bake.meshes[0].geometry); // the room's mesh 0 is its floor
            const TechniqueDraw draw{.mesh = &floorMesh};
            const TechniqueFrame frame{.camera = kFloorCamera};
            const Plan plan = compile(floorOnly, {.form = Form::MultiTexture}, context.capabilities());
            const auto times = program::timeFrames(
                context, static_cast<std::uint32_t>(plan.passes.size()), bench.frames, [&](GpuTimer& timer) {
                    renderer.render(plan, floorOnly, std::span(&draw, 1), frame, floorTarget, &timer);
                });
            Image rendered = readback(context, floorTarget);
            for (float& value : rendered.pixels)
                value = static_cast<float>(value / baked.exposure); // back to irradiance
            const auto error = program::compareImages(rendered, perPixel, 3, {}, 1.0 / floorPeak);
            char setting[64];
            std::snprintf(setting, sizeof setting, "%g texels/m", texelsPerUnit);
            printRow("light-map resolution", setting, times.medianMs, error,
                     "atlas " + std::to_string(baked.bake.atlases[0].size()) + "^2, bake " +
                         std::to_string(baked.bakeSeconds) + " s");
            nlohmann::json entry = program::ledgerEntry("lightmap_resolution", "multitexture", std::nullopt,
                                                        plan.passes.size(), times, error);
            entry["knob"] = "texels_per_unit";
            entry["texels_per_unit"] = texelsPerUnit;
            entry["atlas_size"] = baked.bake.atlases[0].size();
            entry["bake_seconds"] = baked.bakeSeconds;
            results.push_back(entry);
        }

        // ---- Forms: the whole room, against the CPU reference of the two-stage technique ----
        const auto baked = program::bakeRoom(formsResolution, scratch.path);
        const Technique lightMapped = program::bakedRoomTechnique(baked);
        const GpuMesh roomMesh(context, baked.merged);
        const TechniqueDraw draw{.mesh = &roomMesh};
        const TechniqueFrame frame{.camera = program::roomCamera()};
        const RenderTarget timed(context,
                                 {.width = roomWidth, .height = roomHeight, .format = TargetFormat::Rgba32F});
        const RenderTarget small(
            context, {.width = errorWidth, .height = errorHeight, .format = TargetFormat::Rgba32F});
        const MeshReference reference = referenceTechniqueMesh(
            lightMapped, baked.merged, {.camera = frame.camera, .width = errorWidth, .height = errorHeight});
        auto measure = [&](const Technique& technique, Form form, IntermediatePrecision intermediate) {
            const Plan plan =
                compile(technique, {.form = form, .intermediate = intermediate}, context.capabilities());
            const auto times = program::timeFrames(
                context, static_cast<std::uint32_t>(plan.passes.size()), bench.frames, [&](GpuTimer& timer) {
                    renderer.render(plan, technique, std::span(&draw, 1), frame, timed, &timer);
                });
            renderer.render(plan, technique, std::span(&draw, 1), frame, small);
            const auto error =
                program::compareImages(readback(context, small), reference.image, 3, reference.reliable);
            return std::tuple{plan.passes.size(), times, error};
        };
        using Setting = std::pair<Form, IntermediatePrecision>;
        const Setting settings[] = {{Form::MultiTexture, IntermediatePrecision::Rgba8},
                                    {Form::MultiPass, IntermediatePrecision::Rgba8},
                                    {Form::MultiPass, IntermediatePrecision::Rgba16F},
                                    {Form::MultiPass, IntermediatePrecision::Rgba32F}};
        for (const auto& [form, intermediate] : settings) {
            const auto [passes, times, error] = measure(lightMapped, form, intermediate);
            const bool multipass = form == Form::MultiPass;
            const std::string setting = std::string(formName(form)) +
                                        (multipass ? " " + std::string(intermediateName(intermediate)) : "");
            printRow("light-map form", setting, times.medianMs, error);
            nlohmann::json entry = program::ledgerEntry(
                "lightmap_form", std::string(formName(form)),
                multipass ? std::optional<std::string>(intermediateName(intermediate)) : std::nullopt, passes,
                times, error);
            entry["knob"] = "form";
            entry["texels_per_unit"] = formsResolution;
            results.push_back(entry);
        }
        std::vector<const MeshData*> surfaces; // the room's surfaces share the bricks
        for (const auto& mesh : baked.bake.meshes)
            surfaces.push_back(&mesh.geometry);
        const auto check =
            checkPrelighting(lightMapped, surfaces, context.capabilities().maxImageDimension2D);
        const auto atlasSize = static_cast<std::uint32_t>(baked.bake.atlases[0].size());
        // The atlas's own size, then doubled towards the size that keeps the colour's detail (at most 2048:
        // beyond, the preprocess takes many seconds on a CPU device).
        std::vector<std::uint32_t> prelitSizes{atlasSize};
        while (prelitSizes.back() < std::min(check.sizeToKeepDetail, 2048u) && prelitSizes.size() < 3)
            prelitSizes.push_back(2 * prelitSizes.back());
        for (const std::uint32_t size : prelitSizes) {
            Image texture;
            const auto preprocess = program::timeWallClock(
                1, [&] { texture = renderPrelitTexture(*engine, lightMapped, baked.merged, size); });
            const auto file = scratch.path / ("prelit-" + std::to_string(size) + ".exr");
            writeImage(file.string(), texture);
            const auto [passes, times, error] =
                measure(prelitTechnique(lightMapped, file), Form::MultiTexture, IntermediatePrecision::Rgba8);
            printRow("light-map form", "prelit " + std::to_string(size) + "^2", times.medianMs, error,
                     "preprocess " + std::to_string(preprocess.medianMs) + " ms");
            nlohmann::json entry =
                program::ledgerEntry("lightmap_form", "prelit", std::nullopt, passes, times, error);
            entry["knob"] = "form";
            entry["texels_per_unit"] = formsResolution;
            entry["prelit_size"] = size;
            entry["preprocess_ms"] = preprocess.medianMs;
            results.push_back(entry);
        }
        std::cout << "\npre-lighting the room: " << (check.reason.empty() ? "appealing" : check.reason)
                  << "; the colour's detail needs " << check.sizeToKeepDetail << " texels a side\n";
        if (!bench.json.empty()) {
            program::writeLedger(
                bench.json,
                {{"device", context.capabilities().deviceName},
                 {"floor_size", floorSize},
                 {"room_size", roomSize},
                 {"error_size", errorSize},
                 {"frames", bench.frames},
                 {"note",
                  "lightmap_resolution: error against per-pixel lighting of the floor, in 1/255 of its "
                  "brightest irradiance; lightmap_form: error against the CPU mesh reference, RGBA32F "
                  "targets; time: GPU median, per-pixel CPU lighting by wall clock"},
                 {"results", results}});
            std::cout << "wrote " << bench.json << "\n";
        }
    });
}
