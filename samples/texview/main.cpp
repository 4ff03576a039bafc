// texview: renders a glTF 2.0 scene (.gltf or .glb) with its metallic-roughness materials, lit by an
// environment map, or with the lecture's classic techniques on the same materials; --explain prints which
// shader variants and passes the scene needs and why, and which images were decoded.
#include "program.hpp"
#include "texgraph/environment_sources.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/render_target.hpp"
#include "texgraph/sampler_cache.hpp"
#include "texgraph/view_renderer.hpp"

#include <cmath>
#include <functional>
#include <iostream>
#include <optional>
#include <sstream>

namespace {

// The environment a scene is lit by: the closed-form sky, a folder of cube faces, or an image file (2:1
// equirectangular, else a 4:3 horizontal cross).
texgraph::EnvironmentImages loadEnvironment(const std::string& spec, int size) {
    using texgraph::EnvironmentOrigin;
    if (spec == "procedural")
        return texgraph::makeEnvironment(texgraph::EnvironmentMapKind::Cube, size,
                                         EnvironmentOrigin::Procedural, {});
    const std::filesystem::path path(spec);
    if (std::filesystem::is_directory(path))
        return texgraph::makeEnvironment(texgraph::EnvironmentMapKind::Cube, size,
                                         EnvironmentOrigin::CubeFaces, path);
    const auto probe = texgraph::readImage(path, texgraph::ColorSpace::Linear);
    const auto origin =
        probe.width == 2 * probe.height ? EnvironmentOrigin::Equirectangular : EnvironmentOrigin::CubeCross;
    return texgraph::makeEnvironment(texgraph::EnvironmentMapKind::Cube, size, origin, path);
}

// YAW,PITCH,DIST; nothing when the text is not that.
std::optional<std::array<float, 3>> parseOrbit(const std::string& text) {
    std::array<float, 3> values{};
    char comma1 = 0, comma2 = 0;
    std::istringstream in(text);
    if (!(in >> values[0] >> comma1 >> values[1] >> comma2 >> values[2]) || comma1 != ',' || comma2 != ',' ||
        !in.eof() || !std::isfinite(values[0]) || !std::isfinite(values[1]) || !std::isfinite(values[2]) ||
        values[2] < 0.0f)
        return std::nullopt;
    return values;
}

// Usage errors are found while parsing, so that they exit 2 like every other usage error.
CLI::Validator checkedBy(std::function<bool(const std::string&)> valid, std::string message) {
    return CLI::Validator(
        [valid = std::move(valid), message = std::move(message)](std::string& text) {
            return valid(text) ? std::string() : message + ", got \"" + text + "\"";
        },
        "");
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Render a glTF scene with texgraph", "texview");
    std::string scenePath, out, size = "1024x768", orbit, env = "procedural", shading = "pbr",
                                debugView = "none";
    int cameraIndex = -1, envSize = 128;
    float exposure = 1.0f;
    bool explain = false;
    texgraph::program::EngineOptions engineOptions;
    app.add_option("scene", scenePath, "A .gltf or .glb file")->required();
    app.add_option("--out", out, "Output image, .png or .exr (linear); default: <scene name>.png here")
        ->check(checkedBy(
            [](const std::string& text) {
                const auto extension = std::filesystem::path(text).extension();
                return extension == ".png" || extension == ".exr";
            },
            "expected a .png or .exr file"));
    app.add_option("--size", size, "Image size WxH")
        ->capture_default_str()
        ->check(texgraph::program::sizeCheck());
    auto* camera = app.add_option("--camera", cameraIndex, "Use the file's camera N (in scene order)")
                       ->check(CLI::NonNegativeNumber);
    app.add_option("--orbit", orbit,
                   "Orbit camera YAW,PITCH,DIST (degrees, degrees, scene units; DIST 0 frames)")
        ->excludes(camera)
        ->check(checkedBy([](const std::string& text) { return parseOrbit(text).has_value(); },
                          "expected YAW,PITCH,DIST (numbers, DIST not negative)"));
    app.add_option("--env", env, "procedural, a folder of cube faces (px, nx, ...), or an image file")
        ->capture_default_str();
    app.add_option("--env-size", envSize, "Cube face size the environment is prefiltered at")
        ->capture_default_str()
        ->check(CLI::IsMember({8, 16, 32, 64, 128, 256, 512}));
    app.add_option("--shading", shading, "pbr or classic")
        ->capture_default_str()
        ->check(CLI::IsMember({"pbr", "classic"}));
    app.add_option("--debug-view", debugView,
                   "none, base-color, normal, metallic, roughness, occlusion, emissive, uv0 or uv1")
        ->capture_default_str()
        ->check(
            checkedBy([](const std::string& text) { return texgraph::viewDebugFromName(text).has_value(); },
                      "unknown debug view"));
    app.add_option("--exposure", exposure, "Scale of the linear colour before it is stored")
        ->capture_default_str()
        ->check(CLI::Range(1e-6f, 1e6f));
    app.add_flag("--explain", explain, "Print the variants, passes and images the scene needs, and why");
    texgraph::program::addEngineOptions(app, engineOptions);

    return texgraph::program::run(app, argc, argv, [&] {
        const auto [width, height] = texgraph::program::parseSize(size);
        const auto debug = texgraph::viewDebugFromName(debugView);
        const auto orbitValues = orbit.empty() ? std::array<float, 3>{0, 0, 0} : *parseOrbit(orbit);
        // Everything from files first: a bad scene or environment fails before the device is touched and
        // leaves nothing written.
        const texgraph::ViewScene scene = texgraph::loadViewScene(scenePath);
        for (const auto& warning : scene.warnings)
            std::cerr << "texview: warning: " << warning << "\n";
        if (cameraIndex >= static_cast<int>(scene.cameras.size()))
            throw texgraph::Error(scenePath + ": has " + std::to_string(scene.cameras.size()) +
                                  " cameras; --camera " + std::to_string(cameraIndex) + " does not exist");
        const auto environment = texgraph::prefilterEnvironment(loadEnvironment(env, envSize), envSize);
        const std::filesystem::path output =
            out.empty() ? std::filesystem::path(std::filesystem::path(scenePath).stem().string() + ".png")
                        : std::filesystem::path(out);
        const bool linearOutput = output.extension() == ".exr";

        auto engine = texgraph::program::createEngine(engineOptions);
        texgraph::SamplerCache samplers(engine->context);
        texgraph::ViewRenderer renderer(engine->context, engine->shaders, samplers, scene, environment,
                                        engine->pipelineCache.get());
        const texgraph::ViewSettings settings{.shading = shading == "pbr" ? texgraph::ViewShading::Pbr
                                                                          : texgraph::ViewShading::Classic,
                                              .debug = *debug,
                                              .exposure = exposure};
        if (explain) std::cout << texgraph::explainViewAnalysis(scene, renderer.analysis(settings.shading));
        const float aspect = static_cast<float>(width) / static_cast<float>(height);
        const auto frame =
            cameraIndex >= 0
                ? texgraph::cameraFrame(scene.cameras[static_cast<std::size_t>(cameraIndex)], aspect)
                : texgraph::orbitFrame(scene, aspect, orbitValues[0], orbitValues[1], orbitValues[2]);
        const texgraph::RenderTarget target(
            engine->context,
            {.width = width,
             .height = height,
             .format = linearOutput ? texgraph::TargetFormat::Rgba32F : texgraph::TargetFormat::Rgba8Srgb});
        renderer.render(target, frame, settings);
        texgraph::writeImage(output, texgraph::readback(engine->context, target));
        std::cout << "texview: wrote " << output.string() << " (" << renderer.stats().pipelinesBuilt
                  << " pipelines, " << renderer.stats().texturesUploaded << " textures, "
                  << scene.decodedImages << " of " << scene.images.size() << " images decoded)\n";
    });
}
