// texgraph-envmap: environment mapping (the lecture's "Environment Mapping" to "Partially Reflective
// Objects"). A reflective torus among a checkered floor and three coloured balls reflects an environment
// map of --map kind: the closed-form sky (--source procedural), a file (cube faces in a folder, a 4:3 cross,
// or a lat/long image), or the scene itself (--source scene: a cube map rendered from the torus's centre
// with the torus left out, converted on the device to --map, recaptured every one of --frames frames as the
// balls circle). --eval vertex computes the reflection only at the vertices, --eval pixel at every pixel;
// --reflectivity below 1 mixes in the torus's own bricks.
#include "technique_sample.hpp"
#include "texgraph/environment_technique.hpp"
#include "texgraph/gpu/environment_capture.hpp"
#include "texgraph/gpu/sampler_cache.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/technique_names.hpp"

#include <chrono>
#include <glm/gtc/matrix_transform.hpp>
#include <iostream>

using namespace texgraph;

namespace {

// A lit, textured object of the scene.
Technique litTechnique(const std::string& name, ProceduralTexture texture) {
    Stage stage;
    stage.texture = {.kind = TextureSource::Kind::Procedural, .procedural = texture};
    stage.sampler = SamplerDesc::trilinear(Wrap::Repeat);
    stage.mode = EnvMode::Modulate;
    return {.name = name, .stages = {stage}, .primary = PrimaryColor::LightingPerPixel};
}

std::pair<EnvironmentOrigin, std::string> originOf(const std::string& source) {
    if (source == "procedural") return {EnvironmentOrigin::Procedural, ""};
    if (source == "scene") return {EnvironmentOrigin::Scene, ""};
    if (std::filesystem::is_directory(source)) return {EnvironmentOrigin::CubeFaces, source};
    const Image image = readImage(source, ColorSpace::Linear); // throws naming the file
    if (4 * image.height == 3 * image.width) return {EnvironmentOrigin::CubeCross, source};
    if (image.width == 2 * image.height) return {EnvironmentOrigin::Equirectangular, source};
    throw Error(source + ": neither a 4:3 cube cross nor a 2:1 lat/long image (" +
                std::to_string(image.width) + " x " + std::to_string(image.height) + ")");
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("A reflective torus with cube, sphere, lat/long or dual-paraboloid environment maps",
                 "texgraph-envmap");
    program::TechniqueSampleOptions options;
    program::addTechniqueSampleOptions(app, options, "out/envmap.png");
    std::string map = "cube", source = "procedural", eval = "pixel";
    float reflectivity = 1.0f;
    int size = 128, frames = 1;
    app.add_option("--map", map, "cube, sphere, latlong or paraboloid")
        ->capture_default_str()
        ->check(CLI::IsMember({"cube", "sphere", "latlong", "paraboloid"}));
    app.add_option("--source", source,
                   "procedural, scene, or a file: cube-face folder, cross, lat/long image")
        ->capture_default_str();
    app.add_option("--eval", eval, "Where the reflection is computed: vertex or pixel")
        ->capture_default_str()
        ->check(CLI::IsMember({"vertex", "pixel"}));
    app.add_option("--reflectivity", reflectivity, "1: a mirror; less mixes in the surface's bricks")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 1.0f));
    app.add_option("--map-size", size, "Environment map texels per side")
        ->capture_default_str()
        ->check(CLI::Range(4, 2048));
    app.add_option("--frames", frames, "Frames rendered (scene maps are recaptured each)")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));

    return program::run(app, argc, argv, [&] {
        const auto [width, height] = program::parseSize(options.size);
        const EnvironmentMapKind kind = map == "cube"      ? EnvironmentMapKind::Cube
                                        : map == "sphere"  ? EnvironmentMapKind::Sphere
                                        : map == "latlong" ? EnvironmentMapKind::LatLong
                                                           : EnvironmentMapKind::DualParaboloid;
        const auto [origin, path] = originOf(source);
        const Technique torusTechnique = reflectiveTechnique(
            "reflective torus",
            {.map = kind,
             .from = origin,
             .path = path,
             .size = size,
             .evaluation = eval == "vertex" ? Evaluation::PerVertex : Evaluation::PerPixel,
             .reflectivity = reflectivity,
             .surface = {.kind = TextureSource::Kind::Procedural,
                         .procedural = {.kind = ProceduralKind::Bricks, .size = 256}}});
        // The torus, the floor and three balls, each a technique with its plan.
        std::vector<Technique> techniques{torusTechnique, litTechnique("floor", {.size = 256, .cells = 16})};
        for (const glm::vec4 colour : {glm::vec4(0.9f, 0.2f, 0.15f, 1), glm::vec4(0.2f, 0.8f, 0.3f, 1),
                                       glm::vec4(0.2f, 0.4f, 0.95f, 1)})
            techniques.push_back(litTechnique("ball", {.size = 64,
                                                       .cells = 4,
                                                       .colorA = colour,
                                                       .colorB = glm::vec4(glm::vec3(colour) * 0.5f, 1.0f)}));

        auto engine = program::createEngine(options.engine);
        const Context& context = engine->context();
        SamplerCache& samplers = engine->samplers();
        TechniqueRenderer renderer = engine->techniqueRenderer();
        EnvironmentConverter converter(context, engine->shaders(), samplers);
        const GpuMesh torus(context, makeTorus(0.8f, 0.32f, 64, 32)),
            ball(context, makeUvSphere(0.35f, 32, 16));
        const GpuMesh floor(context, makePlane(4.0f, {0.0f, 0.0f}, {4.0f, 4.0f}));
        std::vector<Plan> plans;
        std::vector<SceneObject> scene;
        for (const Technique& technique : techniques)
            plans.push_back(compile(technique,
                                    {.form = *formFromName(options.form),
                                     .intermediate = *intermediateFromName(options.intermediate)},
                                    context.capabilities()));
        for (std::size_t i = 0; i < techniques.size(); ++i)
            scene.push_back({.name = techniques[i].name,
                             .technique = &techniques[i],
                             .plan = &plans[i],
                             .draws = {{.mesh = i == 0   ? &torus
                                                : i == 1 ? &floor
                                                         : &ball}}});
        scene[1].draws[0].model = glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, -0.6f});
        const GpuEnvironment captured(context, EnvironmentMapKind::Cube, size);
        const GpuEnvironment converted(context, kind, size);
        const RenderTarget output(context,
                                  {.width = width, .height = height, .format = TargetFormat::Rgba8Srgb});
        TechniqueFrame frame{.camera = {.eye = {0.0f, -3.6f, 1.6f}, .target = {0.0f, 0.0f, -0.1f}},
                             .clearColor = {0.35f, 0.45f, 0.6f, 1.0f}};
        double captureMs = 0.0;
        for (int f = 0; f < frames; ++f) {
            for (int i = 0; i < 3; ++i) { // the balls circle the torus
                const float angle =
                    glm::radians(120.0f * static_cast<float>(i) + 12.0f * static_cast<float>(f));
                scene[2 + static_cast<std::size_t>(i)].draws[0].model =
                    glm::translate(glm::mat4(1.0f), {1.7f * std::cos(angle), 1.7f * std::sin(angle), -0.25f});
            }
            if (origin == EnvironmentOrigin::Scene) {
                const auto start = std::chrono::steady_clock::now();
                TechniqueFrame captureFrame = frame; // the torus, the one reader of the map, is left out
                captureFrame.sceneEnvironment.reset();
                captureEnvironment(renderer, scene, &scene[0], captureFrame, glm::vec3(0.0f), captured);
                if (kind != EnvironmentMapKind::Cube) converter.convert(captured.view(), converted);
                frame.sceneEnvironment =
                    kind == EnvironmentMapKind::Cube ? captured.view() : converted.view();
                captureMs +=
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                        .count();
            }
            renderScene(renderer, scene, frame, output);
        }
        writeImage(options.out, readback(context, output));
        std::cout << "texgraph-envmap: " << map << " map (" << size << " texels a side) from " << source
                  << ", reflection per " << eval << ", reflectivity " << reflectivity << ", "
                  << plans[0].passes.size() << " pass(es) for the torus (" << formName(plans[0].form)
                  << ")\n";
        if (origin == EnvironmentOrigin::Scene)
            std::cout << "captured the scene without the torus " << frames
                      << " time(s): " << captureMs / frames << " ms a frame (six faces"
                      << (kind == EnvironmentMapKind::Cube ? "" : " and the conversion") << ")\n";
        std::cout << "texgraph-envmap: wrote " << options.out << "\n";
    });
}
