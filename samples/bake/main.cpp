// texgraph-bake: bakes light maps for a glTF model or a built-in scene, as the lecture's "Light Mapping"
// describes: charts of near co-planar triangles, projected onto their planes and packed into atlases; every
// texel mapped back to the surface and lit by point, spot and directional lights with ray-cast shadows, by
// a sky, by emissive surfaces and by light bounced off other surfaces (Monte Carlo paths), and optionally
// ambient occlusion. Writes the light map (EXR), a preview (PNG) and the model with its light-map UV set
// (glTF).
#include "bake_defaults.hpp"
#include "bake_summary.hpp"
#include "environment_option.hpp"
#include "program.hpp"
#include "progress_bar.hpp"
#include "texgraph/environment_sources.hpp"
#include "texgraph/gltf_mesh_io.hpp"
#include "texgraph/lightmap_bake.hpp"
#include "texgraph/lightmap_outputs.hpp"
#include "undersampled_charts.hpp"

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>

namespace lm = texgraph::lightmap;

int main(int argc, char** argv) {
    CLI::App app("Bake light maps for a glTF model or a built-in scene", "texgraph-bake");
    std::string model, builtin, out, lightsFile;
    lm::BakeOptions options;
    int aoSamples = -1;
    app.add_option("model", model, "glTF model (.gltf or .glb)");
    app.add_option("--builtin", builtin, "Built-in scene instead of a model: plane-point or room");
    app.add_option("--out", out, "Output folder")->required();
    app.add_option("--lights", lightsFile,
                   "Lights file (JSON); default: the model's KHR_lights_punctual lights");
    double texelsPerUnit = 0.0;
    app.add_option("--texels-per-unit", texelsPerUnit,
                   "Light-map texels per world unit (default: about 65536 texels over the scene's surface)")
        ->check(CLI::PositiveNumber);
    app.add_option("--angle", options.charting.maxAngleDegrees,
                   "Largest angle between neighbouring triangles' normals in one chart (a crease), degrees")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 89.0));
    app.add_option("--plane-angle", options.charting.maxPlaneAngleDegrees,
                   "Largest angle between a triangle and its chart's plane, degrees: the stretch bound "
                   "(texels shrink to cos(angle) at worst)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 89.0));
    app.add_option("--padding", options.packing.padding, "Texels between charts")
        ->capture_default_str()
        ->check(CLI::Range(0, 64));
    int atlasSize = 0;
    app.add_option("--atlas-size", atlasSize,
                   "Width and height of each atlas, texels (default: the smallest multiple of 16 that holds "
                   "every chart unsplit in one atlas)")
        ->check(CLI::Range(8, 16384));
    app.add_option("--ao", aoSamples, "Ambient-occlusion samples per texel (overrides the lights file)")
        ->check(CLI::Range(0, 4096));
    app.add_option("--bounces", options.bounces, "Diffuse bounces of the indirect light")
        ->capture_default_str()
        ->check(CLI::Range(0, 16));
    app.add_option("--samples", options.samples,
                   "Paths per texel for the indirect light (sky, emissive surfaces, bounces)")
        ->capture_default_str()
        ->check(CLI::Range(1, 65536));
    std::string env;
    double envIntensity = 1.0;
    app.add_option("--env", env,
                   "Sky light: procedural, a folder of cube faces, or an image (equirectangular .hdr/.exr or "
                   "a cross), as texgraph-view reads them");
    app.add_option("--env-intensity", envIntensity, "Scale of the sky's radiance")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1e6));
    app.add_option("--threads", options.threads, "Worker threads (0: one per hardware thread)")
        ->capture_default_str()
        ->check(CLI::Range(0, 256));
    app.callback([&] {
        if (model.empty() == builtin.empty())
            throw CLI::ValidationError("give either a MODEL or --builtin NAME");
    });

    return texgraph::program::run(app, argc, argv, [&] {
        // Everything is read and checked before the bake starts, and nothing is written until it is done.
        std::optional<lm::LightSet> lights;
        if (!lightsFile.empty()) lights = lm::readLightsFile(lightsFile);
        lm::Scene scene;
        std::optional<texgraph::GltfDocument> document;
        std::string stem = builtin;
        if (!builtin.empty()) {
            scene = lm::builtinScene(builtin);
            document = texgraph::GltfDocument::fromMeshes(scene.meshes, builtin);
        } else {
            std::vector<std::string> warnings;
            document = texgraph::GltfDocument::load(model, &warnings);
            for (const auto& warning : warnings)
                std::cerr << "texgraph-bake: warning: " << warning << "\n";
            scene.meshes = document->sceneMeshes();
            if (scene.meshes.empty())
                throw texgraph::Error(model + ": its scene draws no mesh: nothing to bake");
            scene.lights = document->lights();
            stem = std::filesystem::path(model).stem().string();
        }
        if (lights) scene.lights = *lights;
        if (!env.empty()) {
            // The environment's map frame has +z up; the scene's (glTF's) +y, as texgraph-view draws it.
            // radianceOf refers to the images: they live as long as the sky's function.
            const auto images = std::make_shared<const texgraph::EnvironmentImages>(
                texgraph::program::loadEnvironment(texgraph::program::environmentSource(env, 128)));
            scene.lights.sky = {.radiance =
                                    [images](const glm::dvec3& d) {
                                        return texgraph::sampleEnvironment(*images,
                                                                           texgraph::mapDirectionOfFile(d));
                                    },
                                .intensity = envIntensity};
        }
        if (builtin.empty()) {
            std::vector<std::string> warnings;
            texgraph::applyTextureMeans(scene.meshes, warnings);
            for (const auto& warning : warnings)
                std::cerr << "texgraph-bake: warning: " << warning << "\n";
        }
        if (aoSamples >= 0) options.aoSamples = aoSamples;
        const bool emits =
            std::any_of(scene.meshes.begin(), scene.meshes.end(),
                        [](const lm::SceneMesh& mesh) { return mesh.emission != glm::dvec3(0.0); });
        if (scene.lights.lights.empty() && !scene.lights.sky.radiance && !emits &&
            options.aoSamples.value_or(scene.lights.ambientOcclusion.samples) == 0)
            std::cerr << "texgraph-bake: warning: no lights, no sky, no emissive surface and no ambient "
                         "occlusion: the light map is black\n";

        options.packing.texelsPerUnit =
            texelsPerUnit > 0.0 ? texelsPerUnit : texbake::chosenTexelsPerUnit(scene);
        options.packing.atlasSize = atlasSize > 0 ? atlasSize : texbake::chosenAtlasSize(scene, options);
        texgraph::program::ProgressBar bar("texgraph-bake");
        options.progress = [&bar](std::string_view stage, double fraction) { bar.update(stage, fraction); };
        const lm::BakeResult result = lm::bake(scene, options);
        const auto written = lm::writeBakeOutputs(out, stem, result, *document);

        texbake::printSummary(std::cout, stem, scene, options, result);
        for (const auto& warning :
             texbake::undersampledChartWarnings(scene, result, options.packing.texelsPerUnit))
            std::cerr << "texgraph-bake: warning: " << warning << "\n";
        for (const auto& path : written)
            std::cout << "texgraph-bake: wrote " << path.string() << "\n";
    });
}
