// texgraph-bake: bakes light maps for a glTF model or a built-in scene, as the lecture's "Light Mapping"
// describes: charts of near co-planar triangles, projected onto their planes and packed into atlases; every
// texel mapped back to the surface and lit by point, spot and directional lights with ray-cast shadows (and,
// optionally, ambient occlusion). Writes the light map (EXR), a preview (PNG) and the model with its
// light-map UV set (glTF).
#include "bake_defaults.hpp"
#include "chart_report.hpp"
#include "program.hpp"
#include "progress_bar.hpp"
#include "texgraph/gltf_mesh_io.hpp"
#include "texgraph/lightmap_bake.hpp"
#include "texgraph/lightmap_outputs.hpp"
#include "undersampled_charts.hpp"

#include <iostream>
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
        if (aoSamples >= 0) options.aoSamples = aoSamples;
        if (scene.lights.lights.empty() &&
            options.aoSamples.value_or(scene.lights.ambientOcclusion.samples) == 0)
            std::cerr
                << "texgraph-bake: warning: no lights and no ambient occlusion: the light map is black\n";

        options.packing.texelsPerUnit =
            texelsPerUnit > 0.0 ? texelsPerUnit : texbake::chosenTexelsPerUnit(scene);
        options.packing.atlasSize = atlasSize > 0 ? atlasSize : texbake::chosenAtlasSize(scene, options);
        texgraph::program::ProgressBar bar("texgraph-bake");
        options.progress = [&bar](std::string_view stage, double fraction) { bar.update(stage, fraction); };
        const lm::BakeResult result = lm::bake(scene, options);
        const auto written = lm::writeBakeOutputs(out, stem, result, *document);

        const auto& stats = result.stats;
        const texbake::AtlasUse use = texbake::atlasUse(result);
        auto percent = [](double fraction) { return static_cast<int>(100.0 * fraction + 0.5); };
        std::cout << "texgraph-bake: " << stem << ": " << scene.meshes.size() << " meshes, "
                  << result.packed.charts.size() << " charts (" << result.packed.splitCount << " split) in "
                  << result.packed.atlasCount << " " << options.packing.atlasSize << "x"
                  << options.packing.atlasSize << " atlas(es), " << percent(use.rectangles) << "% used ("
                  << percent(use.footprints) << "% in the charts' bilinear footprints, "
                  << percent(use.triangles) << "% under triangles) at " << options.packing.texelsPerUnit
                  << " texels per unit\n"
                  << "texgraph-bake: " << stats.coveredTexels << " texels baked (" << stats.fallbackTexels
                  << " at sliver centroids), " << stats.dilatedTexels << " dilated, "
                  << stats.skippedTriangles << " degenerate triangles skipped; " << stats.shadowRays
                  << " shadow rays, " << stats.occlusionRays << " occlusion rays\n"
                  << "texgraph-bake: charting " << stats.chartingSeconds << " s, baking "
                  << stats.bakingSeconds << " s, dilation " << stats.dilationSeconds << " s\n";
        std::cout << "texgraph-bake: "
                  << texbake::chartReport(texbake::chartStretch(scene, result.packed),
                                          options.packing.texelsPerUnit)
                  << "\n";
        for (const auto& warning :
             texbake::undersampledChartWarnings(scene, result, options.packing.texelsPerUnit))
            std::cerr << "texgraph-bake: warning: " << warning << "\n";
        for (const auto& path : written)
            std::cout << "texgraph-bake: wrote " << path.string() << "\n";
    });
}
