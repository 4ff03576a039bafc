// The built-in demo scene: procedural textures (checker, bricks, noise) on spheres, a floor and a wall, lit
// by one directional light, showing REPEAT, MIRRORED_REPEAT and CLAMP_TO_BORDER, and nearest against
// trilinear anisotropic filtering. It needs no input file. It grows into a contact sheet as techniques land.
#pragma once

#include "texgraph/image.hpp"

#include <cstdint>

namespace texgraph {

class Engine;

struct DemoSceneOptions {
    std::uint32_t width = 1024;
    std::uint32_t height = 768;
    std::uint32_t samples = 4;
};

struct DemoSceneResult {
    Image image;            // sRGB-encoded RGBA8
    double gpuMilliseconds; // the scene's render pass, from timestamps
};

DemoSceneResult renderDemoScene(Engine& engine, const DemoSceneOptions& options = {});

} // namespace texgraph
