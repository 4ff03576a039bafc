// A second oracle for texgraph's renders: the technique's OpenGL 1.x fixed-function equivalent, drawn by
// OSMesa (Mesa's software OpenGL) into a client RGBA8 buffer. The geometry, camera and texels are texgraph's
// own (the same MeshData triangles, the same view and projection, the engine's images and mip levels), so
// that only filtering and arithmetic can differ. What fixed function cannot express is refused with a
// texgraph::Error that says why, never approximated.
#pragma once

#include "texgraph/camera.hpp"
#include "texgraph/image.hpp"
#include "texgraph/mesh.hpp"
#include "texgraph/technique.hpp"

#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace texgraph::testing {

// Whether this build has OSMesa: without it renderWithGl throws, and tests skip with kGlOracleMissing.
bool glOracleAvailable();
inline constexpr const char* kGlOracleMissing = "OpenGL oracle: OSMesa (libosmesa6-dev) is not installed";

// Why `technique` has no fixed-function equivalent that the oracle draws, or nothing when it has one.
std::optional<std::string> glRefusal(const Technique& technique);

struct GlScene {
    const MeshData* mesh = nullptr;
    glm::mat4 model{1.0f};
    Camera camera;
    std::uint32_t width = 64, height = 64;
    DirectionalLight light; // the engine's default frame light unless a test changes both
    glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f};
    std::filesystem::path baseDir; // for file textures
};

struct GlRender {
    Image image; // linear U8 RGBA, top row first: what an RGBA8 UNORM target holds
    // 1 where the mesh covers the pixel (drawn again flat, with the technique's depth test and culling but
    // no texturing, alpha test or blending), row-major: tests leave out silhouette pixels, where two
    // rasterizers may legitimately disagree.
    std::vector<std::uint8_t> covered;
};

// Draws `technique` on the scene's mesh with OpenGL fixed function. Throws texgraph::Error with glRefusal's
// reason for techniques it cannot draw, and when OSMesa is missing or fails.
GlRender renderWithGl(const Technique& technique, const GlScene& scene);

// How GL draws the main chain. MultiTexture: every stage on its own unit in one pass. MultiPass: one pass per
// stage on unit 0, combined in the framebuffer as engines without enough units did (Quake III's blendFunc
// shorthands): stage 0 as its env mode says, then REPLACE unblended, MODULATE as DST_COLOR, ZERO, ADD as
// ONE, ONE and DECAL as SRC_ALPHA, ONE_MINUS_SRC_ALPHA, each later pass at depth EQUAL without writes.
// Other env modes have no such form (an Error says which stage). FRAMEBUFFER passes are drawn as they are in
// both.
enum class GlForm { MultiTexture, MultiPass };

// For benchmarks: the textures uploaded once, then `warmUpFrames` + `frames` frames drawn (cleared, every
// chain, glFinish), each timed on the host's clock; the warm-up frames are not counted.
struct GlTimedRender {
    Image image; // the last frame, as GlRender::image
    std::vector<double> frameMs;
    std::size_t passes = 0; // draws per frame
};
GlTimedRender timeWithGl(const Technique& technique, const GlScene& scene, int warmUpFrames, int frames,
                         GlForm form = GlForm::MultiTexture);

} // namespace texgraph::testing
