// The built-in room baked by texgraph-bake's engine (lightmap_bake.hpp) and made ready to draw: its meshes
// merged into one, with their light-map coordinates, and its light map written as a linear EXR scaled by an
// exposure, so that MODULATE keeps it in [0, 1]. Shared by texgraph-lightmap --bake and
// texgraph-bench-lightmap.
#pragma once

#include "texgraph/camera.hpp"
#include "texgraph/lightmap_bake.hpp"
#include "texgraph/technique.hpp"

#include <filesystem>

namespace texgraph::program {

struct BakedRoom {
    lightmap::Scene scene;
    lightmap::BakeResult bake;
    MeshData merged;                    // every mesh of the room, with uv1 into the one atlas
    double exposure = 1.0;              // the light map's file holds irradiance x exposure
    std::filesystem::path lightMapFile; // RGB, linear float
    double bakeSeconds = 0.0;           // the whole bake, wall clock
};

// Bakes the room at `texelsPerUnit` into one atlas (the smallest power-of-two size it fits) and writes the
// light map to `folder`/room_lightmap_<texelsPerUnit>.exr. The exposure maps the given quantile of the
// covered texels' largest channel to 1 (1.0: the brightest texel).
BakedRoom bakeRoom(double texelsPerUnit, const std::filesystem::path& folder, double exposureQuantile = 1.0,
                   int threads = 0);

// A light map from a file on UV1, bilinear without mip maps (an atlas's coarser levels would average
// neighbouring charts, which dilation separates only at full resolution), clamped, MODULATE.
Stage bakedLightMapStage(const std::filesystem::path& file);

// Bricks on UV0 modulated by the room's light map: the light-mapped technique of the lecture's first form.
Technique bakedRoomTechnique(const BakedRoom& room);

// Looking into the room through its open front, down at the box and its shadows (the room is y-up).
Camera roomCamera();

} // namespace texgraph::program
