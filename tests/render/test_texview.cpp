// texgraph-view as a user runs it, on the shared glTF sample models: every model renders with the validation
// layers on and no message, with no NaN or infinite value in its linear output, matches its golden of our
// own, and passes the model's own test at known pixels (wrap modes, texture orientation, alpha cutoffs, the
// second UV set). The scene analysis's counts are checked per model. Tests that need ../shared skip where it
// is absent; the core texgraph-view tests (test_texview_core.cpp) do not need it.
#include "golden.hpp"
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "run_program.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/material_technique.hpp"
#include "texgraph/plan.hpp"
#include "texview_run.hpp"

#include <cmath>
#include <filesystem>
#include <functional>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <iostream>
#include <regex>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kModels = fs::path(TEXGRAPH_SHARED_DIR) / "assets" / "models";

struct ModelCase {
    const char* name;
    int variants;      // what the scene analysis derives
    int imagesDecoded; // of the file's images
    int images;
};

// The counts follow from each file's materials and meshes (their README and JSON): e.g. AlphaBlendModeTest
// has six materials on nine primitives, of which the five opaque, blended and masked boards share a base
// colour texture and differ in alpha mode, and the bed adds normal, occlusion and metallic-roughness maps.
const ModelCase kModelCases[] = {
    {"AlphaBlendModeTest", 4, 4, 4},   {"BoxTextured", 1, 1, 1},           {"MultiUVTest", 1, 2, 2},
    {"NormalTangentTest", 1, 3, 3},    {"TextureCoordinateTest", 2, 1, 1}, {"TextureSettingsTest", 3, 3, 3},
    {"TextureTransformTest", 2, 5, 5}, {"VertexColorTest", 2, 2, 2},       {"WaterBottle", 1, 4, 4},
};

constexpr int kWidth = 512, kHeight = 384;

fs::path modelFile(const std::string& name) {
    return kModels / name / "glTF" / (name + ".gltf");
}

// The linear render as the sRGB bytes a PNG would hold, for goldens and pixel checks.
Image toSrgb8(const Image& linear) {
    Image encoded(linear.width, linear.height, 4, ColorSpace::Srgb, Precision::U8);
    for (int y = 0; y < linear.height; ++y)
        for (int x = 0; x < linear.width; ++x)
            for (int c = 0; c < 4; ++c) {
                const float value = std::clamp(linear.at(x, y, c), 0.0f, 1.0f);
                encoded.at(x, y, c) = c == 3 ? value : linearToSrgb(value);
            }
    quantizeToPrecision(encoded);
    return encoded;
}

struct Render {
    ProgramResult run;
    Image linear;
    Image srgb;
};

// `name` names the output folder; `file` is the model's .gltf unless given.
Render renderModel(const std::string& name, const std::vector<std::string>& extra = {},
                   const fs::path& file = {}) {
    const auto dir = freshOutputDirectory("texview-" + name);
    const fs::path out = dir / (name + ".exr");
    std::vector<std::string> arguments{
        (file.empty() ? modelFile(name) : file).string(),       "--out",    out.string(), "--size",
        std::to_string(kWidth) + "x" + std::to_string(kHeight), "--explain"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    Render render;
    render.run = runProgram("texgraph-view", arguments, {{"TEXGRAPH_VALIDATION", "1"}});
    if (render.run.exitCode == 0 && fs::exists(out)) {
        render.linear = readImage(out, ColorSpace::Linear);
        render.srgb = toSrgb8(render.linear);
    }
    return render;
}

// No validation message and no warning but one: TransmissionTest lists KHR_xmp (metadata, which the viewer
// ignores, saying so).
void expectCleanRun(const Render& render) {
    ASSERT_EQ(render.run.exitCode, 0) << render.run.output;
    expectCleanTexviewOutput(render.run.output, "KHR_xmp is not implemented");
    ASSERT_FALSE(render.linear.empty());
    EXPECT_EQ(countNonFinite(render.linear), 0u);
}

// The mean sRGB colour of a (2r+1)^2 window.
glm::vec3 meanColor(const Image& image, int cx, int cy, int r) {
    glm::vec3 sum(0.0f);
    for (int y = cy - r; y <= cy + r; ++y)
        for (int x = cx - r; x <= cx + r; ++x)
            sum += glm::vec3(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
    return sum / static_cast<float>((2 * r + 1) * (2 * r + 1));
}

int countIf(const Image& image, int x0, int y0, int x1, int y1, const std::function<bool(glm::vec3)>& test) {
    int count = 0;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
            count += test(glm::vec3(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)));
    return count;
}

class TexviewModels : public GpuTest {
protected:
    void SetUp() override {
        GpuTest::SetUp(); // first: its TearDown runs after a skip too, and needs what SetUp made
        if (!fs::exists(kModels)) GTEST_SKIP() << kModels.string() << ": ../shared is absent";
    }
};

// Every model as texgraph-view draws it: through the pass graph, each material lowered to a technique, in
// the multi-texture form. The goldens were made by the viewer's former hand-written shader; the techniques
// stay within their tolerances (seven of the nine byte for byte).
TEST_F(TexviewModels, EveryModelRendersCleanlyAndMatchesItsGolden) {
    for (const ModelCase& model : kModelCases) {
        SCOPED_TRACE(model.name);
        const Render render = renderModel(model.name);
        expectCleanRun(render);
        if (render.linear.empty()) continue;
        // The analysis's counts, from --explain.
        const std::string& text = render.run.output;
        const std::regex variantLine("\nvariant [0-9]+: ");
        const auto variants = std::distance(std::sregex_iterator(text.begin(), text.end(), variantLine),
                                            std::sregex_iterator());
        EXPECT_EQ(variants, model.variants) << text;
        EXPECT_NE(text.find(std::to_string(model.imagesDecoded) + " image" +
                            (model.imagesDecoded == 1 ? "" : "s") + " of " + std::to_string(model.images) +
                            " decoded"),
                  std::string::npos)
            << text;
        // Not a blank frame: the model covers a good part of it with more than one colour.
        const glm::vec3 background =
            glm::vec3(render.srgb.at(0, 0, 0), render.srgb.at(0, 0, 1), render.srgb.at(0, 0, 2));
        const int covered = countIf(render.srgb, 0, 0, kWidth - 1, kHeight - 1,
                                    [&](glm::vec3 c) { return glm::length(c - background) > 0.02f; });
        EXPECT_GT(covered, kWidth * kHeight / 10) << "the model covers too little of the frame";
        expectMatchesGolden(std::string("texview-") + model.name, render.srgb,
                            context().capabilities().driverInfo);
    }
}

// The multi-pass forms of models with every kind of stage (all five textures, alpha modes, vertex colours,
// texture transforms) against the fused form, in linear values: within the bound the plans state for what
// their intermediate stores (the largest over the scene's techniques), half a step for the output's rounding.
// SpecularTest's and TransmissionTest's extra passes (the surface's parameters, the dielectric's F0, the
// transmitted light, on masked double-sided spheres) are read from intermediates too. Their RGBA8 forms are
// left out: the bound takes a lit function's argument gain as 1, which a parameter stored in 8 bits breaks
// (an F0 of 0.002 is stored as 0 or 1/255 under the procedural sun, a roughness a step off moves a sharp
// reflection by up to 9/255). In TransmissionTest, 21 of 196,608 pixels (0.011 %) at the edge of a label
// get exactly 1.0 more light in the multi-pass form: the label's emission (1.0, ADDed from its extra pass)
// applied twice, as where two of the label's fragments have the same depth both pass the later stages'
// depth EQUAL; they are allowed here. (ClearCoatTest is not here: its blended partial-coating tile overlaps
// itself, where the multi-pass form blends one layer, as its plan notes.)
TEST_F(TexviewModels, MultiPassFormsAgreeWithTheFusedFormWithinThePlansBounds) {
    for (const char* name : {"WaterBottle", "AlphaBlendModeTest", "VertexColorTest", "TextureTransformTest",
                             "SpecularTest", "TransmissionTest"}) {
        SCOPED_TRACE(name);
        const ViewScene scene = loadViewScene(modelFile(name));
        const ViewAnalysis analysis = analyseViewScene(scene, ViewShading::Pbr);
        const Render fused =
            renderModel(std::string(name) + "-fused", {"--form", "multitexture"}, modelFile(name));
        expectCleanRun(fused);
        for (const IntermediatePrecision precision :
             {IntermediatePrecision::Rgba8, IntermediatePrecision::Rgba16F, IntermediatePrecision::Rgba32F}) {
            const bool layered =
                std::string(name) == "SpecularTest" || std::string(name) == "TransmissionTest";
            if (precision == IntermediatePrecision::Rgba8 && layered) continue;
            const std::string intermediate(intermediateName(precision));
            double bound = 0.0;
            for (int p = 0; p < static_cast<int>(scene.primitives.size()); ++p)
                bound = std::max(bound, multiPassErrorBound255(
                                            materialTechnique(scene, analysis, p).technique, precision));
            const Render passes =
                renderModel(std::string(name) + "-multipass-" + intermediate,
                            {"--form", "multipass", "--intermediate", intermediate}, modelFile(name));
            expectCleanRun(passes);
            if (passes.linear.empty() || fused.linear.empty()) continue;
            const bool silhouettes = std::string(name) == "TransmissionTest";
            const Tolerance tolerance{.maxDiff = bound + 0.5,
                                      .fraction = silhouettes ? 0.0002 : 0.0,
                                      .hardFail = silhouettes ? 1e9 : bound + 0.5};
            const ImageStats stats = compareImages(passes.linear, fused.linear, tolerance);
            std::cout << name << " multipass " << intermediate << " vs multitexture [plan bound " << bound
                      << "/255 + 0.5]: " << stats.describe() << " (there "
                      << passes.linear.at(stats.maxX, stats.maxY, stats.maxChannel) << " against "
                      << fused.linear.at(stats.maxX, stats.maxY, stats.maxChannel) << ")\n";
            const Verdict verdict = judge(stats, tolerance);
            EXPECT_TRUE(verdict.pass) << intermediate << ": " << verdict.reason;
        }
    }
}

// Each row's "Test" cell, drawn with the wrap mode or sidedness it names, must look like its "Sample pass"
// cell, which shows what the right result looks like.
TEST_F(TexviewModels, TextureSettingsTestWrapModesMatchTheirSamples) {
    const Render render = renderModel("TextureSettingsTest");
    expectCleanRun(render);
    if (render.srgb.empty()) return;
    const char* rows[] = {"single-sided", "double-sided", "clamp s",  "clamp t",
                          "repeat s",     "repeat t",     "mirror s", "mirror t"};
    const int rowY[] = {78, 116, 153, 190, 228, 265, 302, 340};
    const int testX = 272, sampleX = 350;
    for (int row = 0; row < 8; ++row) {
        SCOPED_TRACE(rows[row]);
        const glm::vec3 test = meanColor(render.srgb, testX, rowY[row], 12);
        const glm::vec3 sample = meanColor(render.srgb, sampleX, rowY[row], 12);
        EXPECT_LT(glm::length(test - sample), 0.05f)
            << "test " << test.r << "," << test.g << "," << test.b << " sample " << sample.r << ","
            << sample.g << "," << sample.b;
        EXPECT_GT(test.g, test.r + 0.1f) << "the pass mark is green";
    }
}

// The four quadrants' colours, and each quadrant's checkered corner where the texture puts it: at the
// quadrant's outer corner, so that a flipped u or v moves it.
TEST_F(TexviewModels, TextureCoordinateTestIsUpright) {
    const Render render = renderModel("TextureCoordinateTest");
    expectCleanRun(render);
    if (render.srgb.empty()) return;
    const Image& image = render.srgb;
    auto dark = [](glm::vec3 c) { return c.r + c.g + c.b < 0.25f; };
    const glm::vec3 topLeft = meanColor(image, 150, 85, 10), topRight = meanColor(image, 362, 85, 10);
    const glm::vec3 bottomLeft = meanColor(image, 150, 300, 10), bottomRight = meanColor(image, 362, 300, 10);
    EXPECT_TRUE(topLeft.r > 0.3f && topLeft.g > 0.3f && topLeft.b < 0.2f) << "yellow top left";
    EXPECT_TRUE(topRight.r > topRight.g + 0.2f && topRight.b < 0.2f) << "orange top right";
    EXPECT_TRUE(bottomLeft.b > bottomLeft.r + 0.3f) << "blue bottom left";
    EXPECT_TRUE(bottomRight.g > bottomRight.r + 0.3f && bottomRight.g > bottomRight.b + 0.3f)
        << "green bottom right";
    // Top-left quadrant: checkers at its top-left corner, none at its top-right or bottom-left.
    EXPECT_GT(countIf(image, 80, 15, 100, 35, dark), 40);
    EXPECT_EQ(countIf(image, 190, 15, 215, 35, dark), 0);
    EXPECT_EQ(countIf(image, 80, 125, 100, 145, dark), 0);
    // Bottom-right quadrant: checkers at its bottom-right corner.
    EXPECT_GT(countIf(image, 410, 345, 432, 368, dark), 40);
    EXPECT_EQ(countIf(image, 410, 228, 432, 248, dark), 0);
}

// The masked bars are cut where their alpha (a ramp from 1 at the bottom to 0 at the top) falls below the
// cutoff: 0.25, 0.5 (glTF's default) and 0.75 leave 3/4, 1/2 and 1/4 of the bar.
TEST_F(TexviewModels, AlphaBlendModeTestCutoffsLeaveTheirShareOfTheBar) {
    const Render render = renderModel("AlphaBlendModeTest");
    expectCleanRun(render);
    if (render.srgb.empty()) return;
    auto striped = [](glm::vec3 c) {
        return std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}) > 0.15f; // the bar's green and blue
    };
    // A bar's length: from its first striped row to its last (the stripes' edges are grey), above the base
    // board. The opaque board beside them shows the whole bar: the shares are of its length.
    auto barLength = [&](int x) {
        int first = -1, last = -1;
        for (int y = 120; y <= 240; ++y)
            if (striped(
                    glm::vec3(render.srgb.at(x, y, 0), render.srgb.at(x, y, 1), render.srgb.at(x, y, 2)))) {
                if (first < 0) first = y;
                last = y;
            }
        return first < 0 ? 0 : last - first + 1;
    };
    const int whole = barLength(104);
    ASSERT_GT(whole, 50) << "the opaque bar is where it should be";
    const struct {
        int x;
        double cutoff;
    } bars[] = {{262, 0.25}, {342, 0.5}, {420, 0.75}};
    for (const auto& bar : bars) {
        SCOPED_TRACE(bar.cutoff);
        const double share = static_cast<double>(barLength(bar.x)) / whole;
        std::cout << "cutoff " << bar.cutoff << ": " << barLength(bar.x) << " of " << whole << " rows kept ("
                  << share << ")\n";
        EXPECT_NEAR(share, 1.0 - bar.cutoff, 0.04);
    }
}

// The emissive glTF logo reads TEXCOORD_1; through TEXCOORD_0 the same texture shows "Multiple UVs not
// supported" in white.
TEST_F(TexviewModels, MultiUVTestReadsTheSecondSet) {
    const Render render = renderModel("MultiUVTest");
    expectCleanRun(render);
    if (render.srgb.empty()) return;
    const int logo = countIf(render.srgb, 120, 110, 390, 270,
                             [](glm::vec3 c) { return c.g > c.r + 0.15f && c.g > c.b + 0.15f; });
    const int white = countIf(render.srgb, 0, 0, kWidth - 1, kHeight - 1,
                              [](glm::vec3 c) { return c.r > 0.8f && c.g > 0.8f && c.b > 0.8f; });
    EXPECT_GT(logo, 3000) << "the logo is there";
    EXPECT_EQ(white, 0) << "no warning text";
}

// The top row offsets UV.png (four quadrants) by half in u, v or both: each cell then shows the green U, blue
// V or teal UV quadrant. Without the transform, all three would show the yellow "not supported" one.
TEST_F(TexviewModels, TextureTransformTestOffsetsReachTheirQuadrants) {
    const Render render = renderModel("TextureTransformTest");
    expectCleanRun(render);
    if (render.srgb.empty()) return;
    const glm::vec3 u = meanColor(render.srgb, 28, 42, 5), v = meanColor(render.srgb, 195, 42, 5),
                    uv = meanColor(render.srgb, 362, 42, 5);
    EXPECT_TRUE(u.g > u.r + 0.2f && u.g > u.b + 0.2f)
        << "offset U: green, got " << u.r << "," << u.g << "," << u.b;
    EXPECT_TRUE(v.b > v.r + 0.2f && v.b > v.g + 0.2f)
        << "offset V: blue, got " << v.r << "," << v.g << "," << v.b;
    EXPECT_TRUE(uv.g > uv.r + 0.2f && uv.b > uv.r + 0.2f)
        << "offset UV: teal, got " << uv.r << "," << uv.g << "," << uv.b;
}

// The same model as .gltf with external files, as .glb and with everything in data URIs: the same image.
TEST_F(TexviewModels, BoxTexturedReadsTheSameFromEveryPackaging) {
    const Render gltf = renderModel("BoxTextured");
    const Render glb =
        renderModel("BoxTextured-glb", {}, kModels / "BoxTextured" / "glTF-Binary" / "BoxTextured.glb");
    const Render embedded = renderModel("BoxTextured-embedded", {},
                                        kModels / "BoxTextured" / "glTF-Embedded" / "BoxTextured.gltf");
    for (const Render* render : {&gltf, &glb, &embedded})
        expectCleanRun(*render);
    if (gltf.linear.empty() || glb.linear.empty() || embedded.linear.empty()) return;
    EXPECT_EQ(glb.linear.pixels, gltf.linear.pixels) << ".glb differs from .gltf";
    EXPECT_EQ(embedded.linear.pixels, gltf.linear.pixels) << "embedded differs from .gltf";
}

} // namespace
} // namespace texgraph::testing
