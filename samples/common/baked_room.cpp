#include "baked_room.hpp"

#include "sample_stages.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/gpu_timer.hpp"
#include "texgraph/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace texgraph::program {
namespace {


MeshData mergeMeshes(const std::vector<lightmap::BakedMesh>& meshes) {
    MeshData merged;
    for (const auto& mesh : meshes) {
        const auto base = static_cast<std::uint32_t>(merged.vertices.size());
        merged.vertices.insert(merged.vertices.end(), mesh.geometry.vertices.begin(),
                               mesh.geometry.vertices.end());
        for (const std::uint32_t index : mesh.geometry.indices)
            merged.indices.push_back(base + index);
    }
    return merged;
}

double exposureFor(const lightmap::Atlas& atlas, double quantile) {
    std::vector<float> brightest;
    for (std::size_t t = 0; t < atlas.kind.size(); ++t)
        if (atlas.kind[t] == lightmap::TexelKind::Covered)
            brightest.push_back(std::max({atlas.irradiance.pixels[3 * t], atlas.irradiance.pixels[3 * t + 1],
                                          atlas.irradiance.pixels[3 * t + 2]}));
    if (brightest.empty()) return 1.0;
    std::sort(brightest.begin(), brightest.end());
    const auto at =
        static_cast<std::size_t>(std::clamp(quantile, 0.0, 1.0) * static_cast<double>(brightest.size() - 1));
    return brightest[at] > 0.0f ? 1.0 / brightest[at] : 1.0;
}

} // namespace

BakedRoom bakeRoom(double texelsPerUnit, const std::filesystem::path& folder, double exposureQuantile,
                   int threads) {
    BakedRoom room{.scene = lightmap::builtinScene("room")};
    // Room for the charts with the padding and shelf waste: about two and a half times their area.
    const double side = std::sqrt(2.5 * lightmap::surfaceArea(room.scene)) * texelsPerUnit;
    int atlasSize = 64;
    while (atlasSize < side)
        atlasSize *= 2;
    // Direct light only: what the lecture's light map holds, and what per-pixel lighting
    // (SurfaceIrradiance) computes, so that the resolution study measures resolution alone.
    lightmap::BakeOptions options{.packing = {.texelsPerUnit = texelsPerUnit, .atlasSize = atlasSize},
                                  .bounces = 0,
                                  .threads = threads};
    const WallClock clock;
    room.bake = lightmap::bake(room.scene, options);
    room.bakeSeconds = clock.elapsedMs() / 1000.0;
    if (room.bake.atlases.size() != 1) {
        std::ostringstream message;
        message << "the room baked at " << texelsPerUnit << " texels per unit needs "
                << room.bake.atlases.size() << " atlases of " << atlasSize << "; one is expected";
        throw Error(message.str());
    }
    room.merged = mergeMeshes(room.bake.meshes);
    room.exposure = exposureFor(room.bake.atlases[0], exposureQuantile);
    Image exposed = room.bake.atlases[0].irradiance;
    for (float& value : exposed.pixels)
        value = static_cast<float>(value * room.exposure);
    std::ostringstream name;
    name << "room_lightmap_" << texelsPerUnit << ".exr";
    std::filesystem::create_directories(folder);
    room.lightMapFile = folder / name.str();
    writeImage(room.lightMapFile.string(), exposed);
    return room;
}

Stage bakedLightMapStage(const std::filesystem::path& file) {
    Stage lightMap;
    lightMap.texture = {.kind = TextureSource::Kind::File, .path = file.string(), .mipmaps = false};
    lightMap.texture.baseFormat = BaseFormat::Rgb;
    lightMap.texture.colorSpace = ColorSpace::Linear;
    lightMap.sampler = SamplerDesc::bilinear(Wrap::ClampToEdge);
    lightMap.texCoord.source = TexCoordSource::Uv1;
    lightMap.mode = EnvMode::Modulate;
    return lightMap;
}

Technique bakedRoomTechnique(const BakedRoom& room) {
    Technique technique;
    technique.name = "baked room";
    technique.stages = {bricksBaseStage({0.72f, 0.36f, 0.22f, 1.0f}, {0.8f, 0.78f, 0.72f, 1.0f}),
                        bakedLightMapStage(room.lightMapFile)};
    return technique;
}

Camera roomCamera() {
    return Camera{.eye = {0.5f, 5.5f, 11.0f},
                  .target = {0.0f, 0.6f, 0.0f},
                  .up = {0.0f, 1.0f, 0.0f},
                  .fovYDegrees = 50.0f};
}

} // namespace texgraph::program
