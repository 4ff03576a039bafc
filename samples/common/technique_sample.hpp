// What the technique samples share: --out, --size WxH, --form, --intermediate (on top of the engine options),
// and a contact sheet that renders one technique per tile and writes one image. A tile that asks for an
// undefined combination is not drawn: it is filled with red and black stripes and listed on stdout.
#pragma once

#include "program.hpp"
#include "texgraph/camera.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/mesh.hpp"
#include "texgraph/plan.hpp"
#include "texgraph/technique.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace texgraph::program {

struct TechniqueSampleOptions {
    std::string out;
    std::string size = "512x512";
    std::string form = "multitexture";
    std::string intermediate = "rgba16f";
    bool rebase = true; // --no-rebase: draw texture coordinates as given, however far from the origin
    EngineFlags engine;
    // What techniques without a light of their own are lit by, and what the tiles render into: RGBA8 sRGB
    // (decoded for display) or RGBA8 UNORM (the values as an OpenGL 1.x framebuffer holds them).
    DirectionalLight light;
    TargetFormat target = TargetFormat::Rgba8Srgb;
};

// --light X,Y,Z (towards the light), --ambient A and --target srgb|unorm, for the samples that draw any
// technique a user gives.
void addLightAndTargetOptions(CLI::App& app, TechniqueSampleOptions& options);

// `extraForms`: forms a sample offers beyond multitexture, multipass and auto (e.g. texgraph-lightmap's
// prelit).
void addTechniqueSampleOptions(CLI::App& app, TechniqueSampleOptions& options, const std::string& defaultOut,
                               const std::vector<std::string>& extraForms = {});

struct Tile {
    std::string label;
    Technique technique;
    glm::vec2 uvMin{0.0f}, uvMax{1.0f}; // the quad's texture coordinates (ignored with a mesh)
    std::optional<MeshData> mesh;       // instead of the quad, seen by a perspective camera
    std::optional<Camera> camera;       // for the mesh, instead of the default view from (0, -4, 2)
};

struct SheetResult {
    std::vector<std::string> marked; // tiles not drawn, with the reason
    std::vector<std::string> plans;  // the plan text of each drawn tile
};

// Renders `tiles` in a grid of `columns` filling a width x height image (sRGB RGBA8) with `engine`. With
// `rebase`, each tile's coordinates are rebased first (texgraph/coordinate_rebase.hpp): a no-op near the
// origin, and far from it the image the same coordinates give near the origin.
Image renderTiles(Engine& engine, const std::vector<Tile>& tiles, int columns, std::uint32_t width,
                  std::uint32_t height, Form form, IntermediatePrecision intermediate,
                  const std::filesystem::path& baseDir, SheetResult& result, bool rebase = true,
                  const DirectionalLight& light = {}, TargetFormat targetFormat = TargetFormat::Rgba8Srgb);

// Renders `tiles` in a grid of `columns` into options.out (each tile is size / columns wide); throws on
// error.
SheetResult renderSheet(const TechniqueSampleOptions& options, const std::vector<Tile>& tiles, int columns,
                        const std::filesystem::path& baseDir = {});

} // namespace texgraph::program
