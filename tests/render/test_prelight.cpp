// The pre-lit form of a light-mapped technique: colour x light map rendered over UV1 into one texture, then
// shown by a single stage, matches the multi-texture form it was made from.
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "quad_render.hpp"
#include "texgraph/gpu/prelight_render.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/technique_json.hpp"

#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

TEST_F(GpuTest, PrelitTextureShowsWhatTheMultiTextureFormShows) {
    const Technique technique =
        readTechniqueFile(std::filesystem::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR) / "light_map_uv1.json");
    const QuadView quad{.size = 64};
    // On the reference quad uv1 spans [0, 1] over the image: a 64 x 64 pre-lit texture has one texel per
    // pixel, sampled at its centre.
    const MeshData plane = makePlane(1.0f, quad.uvMin, quad.uvMax);
    const Image prelit = renderPrelitTexture(engine(), technique, plane, 64);
    const auto dir = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / "prelight";
    std::filesystem::create_directories(dir);
    const auto file = dir / "prelit.exr";
    writeImage(file, prelit);

    const Image multitexture =
        renderTechniqueQuad(engine(), technique, Form::MultiTexture, IntermediatePrecision::Rgba16F, quad);
    const Image shown = renderTechniqueQuad(engine(), prelitTechnique(technique, file), Form::MultiTexture,
                                            IntermediatePrecision::Rgba16F, quad);
    // The pre-lit texture is stored as the EXR's half floats: 0.13/255 below 1.
    const Tolerance tolerance{.maxDiff = 0.15, .fraction = 0.0, .hardFail = 0.15};
    const auto stats = compareImages(shown, multitexture, tolerance);
    std::cout << "pre-lit vs multitexture: " << stats.describe() << "\n";
    EXPECT_TRUE(judge(stats, tolerance).pass) << stats.describe();
    // And it is the colour times the light map, not either alone: darker than the bricks somewhere.
    double darkest = 1.0;
    for (int x = 0; x < 64; ++x)
        darkest = std::min(darkest, static_cast<double>(shown.at(x, 20, 0)));
    EXPECT_LT(darkest, 0.5);
}

} // namespace
} // namespace texgraph::testing
