// Displacement by tessellation (Technique::displacement): the same surface as its CPU form (displaceMesh) in
// both lowerings; draws split so that lavapipe drops no patch (and the proof that it would); no cracks
// where neighbouring patches meet, with a mesh whose split normals do crack to show the check finds them;
// the drawn surface's distance to the exact displaced surface falling with the level; NaN and zero-normal
// inputs that leave no NaN pixel.
#include "bump_check.hpp"
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "mesh_render.hpp"
#include "texgraph/bump.hpp"
#include "texgraph/displacement.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/reference_bump.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <iostream>
#include <limits>

namespace texgraph::testing {
namespace {

constexpr float kScale = 0.08f;
constexpr int kCells = 4;
const MeshView kView{
    .camera = {.eye = {0.0f, -4.2f, 2.6f}, .target = {0.0f, 0.0f, 0.0f}}, .width = 160, .height = 120};

TextureSource sineHeight() {
    return {.kind = TextureSource::Kind::Procedural,
            .procedural = {.kind = ProceduralKind::SineBumps, .size = 256, .cells = kCells},
            .mipmaps = false};
}

Technique displacedChecker(int level) {
    Stage stage;
    stage.texture.procedural = {.kind = ProceduralKind::Checker,
                                .size = 128,
                                .cells = 4,
                                .colorA = {1, 0, 0, 1},
                                .colorB = {0, 0, 1, 1}};
    stage.texture.mipmaps = false;
    stage.sampler = SamplerDesc::bilinear(Wrap::Repeat);
    stage.mode = EnvMode::Replace;
    Technique technique{.name = "displaced checker", .stages = {stage}};
    technique.displacement = {.tessellationLevel = level,
                              .height = sineHeight(),
                              .sampler = SamplerDesc::bilinear(Wrap::Repeat),
                              .scale = kScale};
    return technique;
}

// The renders clear to alpha 0 and every technique here writes alpha 1.
// The technique drawing `primary` (SURFACE_NORMAL, SURFACE_POSITION) as it is, displaced as `technique` is.
Technique showingPrimary(Technique technique, PrimaryColor primary) {
    technique.primary = primary;
    Stage& stage = technique.stages.at(0);
    stage.mode = EnvMode::Combine;
    stage.combine.rgb = {.function = CombineFunction::Replace, .sources = {{{SourceKind::PrimaryColor}}}};
    stage.combine.alpha = {.function = CombineFunction::Replace, .sources = {{{SourceKind::PrimaryColor}}}};
    return technique;
}

bool covered(const Image& image, int x, int y) {
    return image.at(x, y, 3) > 0.5f;
}

struct Comparison {
    std::size_t covered = 0, differing = 0;
    double coverageRatio = 0.0;
};

// Pixels where the two renders differ by more than 2/255, and the ratio of their covered pixel counts.
Comparison compare(const Image& a, const Image& b) {
    Comparison result;
    std::size_t coveredB = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            result.covered += covered(a, x, y);
            coveredB += covered(b, x, y);
            double largest = 0.0;
            for (int c = 0; c < 3; ++c)
                largest = std::max(largest, std::abs(static_cast<double>(a.at(x, y, c)) - b.at(x, y, c)));
            result.differing += largest * 255.0 > 2.0;
        }
    result.coverageRatio =
        coveredB > 0 ? static_cast<double>(result.covered) / static_cast<double>(coveredB) : 0.0;
    return result;
}

// Looks straight down at the top of the tube where both uv seams (u = 0 and v = 0) meet, close enough that
// the tube fills the view: every pixel that shows the background is a crack.
const MeshView kSeamCloseUp{
    .camera = {.eye = {1.2f, 0.0f, 1.0f}, .target = {1.2f, 0.0f, 0.0f}, .up = {1.0f, 0.0f, 0.0f}},
    .width = 160,
    .height = 120};

std::size_t uncoveredPixels(const Image& image) {
    std::size_t uncovered = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            uncovered += !covered(image, x, y);
    return uncovered;
}

void save(const Image& image, const std::string& name) {
    saveForViewing(image, "displacement", name);
}

// Renders with a renderer of its own, so that a test can change how it splits tessellated draws.
Image renderWith(Engine& engine, const Technique& technique, Form form, const MeshData& mesh,
                 const MeshView& view = kView, std::uint32_t patchesPerDraw = 0) {
    const Context& context = engine.context();
    const Plan plan = compile(technique, {.form = form, .intermediate = IntermediatePrecision::Rgba32F},
                              context.capabilities());
    const GpuMesh gpuMesh(context, mesh);
    TechniqueRenderer renderer = engine.techniqueRenderer();
    renderer.setTessellatedPatchesPerDraw(patchesPerDraw);
    const RenderTarget target(
        context,
        {.width = view.width, .height = view.height, .format = TargetFormat::Rgba32F, .depth = true});
    const TechniqueDraw draw{.mesh = &gpuMesh, .model = view.model};
    renderer.render(plan, technique, std::span(&draw, 1), {.camera = view.camera, .clearColor = {0, 0, 0, 0}},
                    target);
    return readback(context, target);
}

Comparison tessellatedAgainstCpu(Engine& engine, int segments, int level, Form form, const std::string& name,
                                 std::uint32_t patchesPerDraw = 0) {
    const MeshData torus = makeTorus(1.2f, 0.5f, segments, segments / 2);
    const Technique tessellated = displacedChecker(level);
    Technique plain = tessellated;
    plain.displacement.tessellationLevel = 0;
    const MeshData displaced =
        displaceMesh(torus, bilinearHeight(makeSineBumps(256, kCells), Wrap::Repeat, Wrap::Repeat),
                     {.level = level, .scale = kScale});
    const Image gpu = renderWith(engine, tessellated, form, torus, kView, patchesPerDraw);
    const Image cpu = renderWith(engine, plain, form, displaced);
    save(gpu, name + "-tessellated");
    save(cpu, name + "-cpu");
    const Comparison result = compare(gpu, cpu);
    std::cout << name << ": " << result.covered << " pixels covered, " << result.differing
              << " differ by more than 2/255, coverage ratio " << result.coverageRatio << "\n";
    return result;
}

class Displacement : public GpuTest {
protected:
    void SetUp() override {
        GpuTest::SetUp();
        if (!context().capabilities().tessellation) GTEST_SKIP() << "the device has no tessellation shaders";
    }
};

TEST_F(Displacement, TessellatedIsTheCpuFormsSurfaceInBothForms) {
    for (const Form form : {Form::MultiTexture, Form::MultiPass}) {
        const auto result = tessellatedAgainstCpu(engine(), 24, 4, form, std::string(formName(form)));
        EXPECT_GT(result.covered, 3000u);
        EXPECT_LT(static_cast<double>(result.differing), 0.03 * static_cast<double>(result.covered))
            << "only along the silhouette";
        EXPECT_NEAR(result.coverageRatio, 1.0, 0.01) << "the present pass draws the displaced surface too";
    }
}

TEST_F(Displacement, PatchCountsFollowTheTessellatorsRings) {
    EXPECT_EQ(tessellatedVerticesPerPatch(1), 3u);
    EXPECT_EQ(tessellatedVerticesPerPatch(2), 7u);
    EXPECT_EQ(tessellatedVerticesPerPatch(3), 12u);
    EXPECT_EQ(tessellatedVerticesPerPatch(16), 217u);
    EXPECT_EQ(tessellatedPatchesPerDraw(16), 302u);
    EXPECT_EQ(tessellatedPatchesPerDraw(32), 80u);
    EXPECT_EQ(tessellatedPatchesPerDraw(64), 20u);
}

// 1024 patches at level 16 make 222,000 vertices. Split into draws of 302 patches the torus is whole; in
// draws of 428 (the split a barycentric-grid count would give) lavapipe loses patches, and the same
// comparison sees the missing triangles.
TEST_F(Displacement, DrawsAreSplitSoNoPatchIsDropped) {
    const auto split = tessellatedAgainstCpu(engine(), 32, 16, Form::MultiTexture, "level-16");
    EXPECT_NEAR(split.coverageRatio, 1.0, 0.01);
    EXPECT_LT(static_cast<double>(split.differing), 0.01 * static_cast<double>(split.covered));
    const auto tooLarge =
        tessellatedAgainstCpu(engine(), 32, 16, Form::MultiTexture, "level-16-unsplit", 428);
    std::cout << "in draws of 428 patches: coverage ratio " << tooLarge.coverageRatio << "\n";
    if (context().capabilities().deviceName.find("llvmpipe") != std::string::npos)
        EXPECT_LT(tooLarge.coverageRatio, 0.99) << "lavapipe drops patches past 65,536 vertices per draw";
}

// The same level on every edge: two triangles sharing an edge cut it at the same points, which move by the
// same height along the same normal, so the surface stays closed. A flat-shaded torus (each triangle its own
// normal) moves the two copies of an edge in different directions, in both forms: the check finds those.
TEST_F(Displacement, SharedEdgesMeetWithoutCracks) {
    const MeshData torus = makeTorus(1.2f, 0.5f, 24, 12);
    const Image smooth = renderWith(engine(), displacedChecker(6), Form::MultiTexture, torus, kSeamCloseUp);
    save(smooth, "cracks-smooth");
    MeshData faceted;
    for (std::size_t t = 0; t + 2 < torus.indices.size(); t += 3) {
        std::array<Vertex, 3> corner{torus.vertices[torus.indices[t]], torus.vertices[torus.indices[t + 1]],
                                     torus.vertices[torus.indices[t + 2]]};
        const glm::vec3 face = glm::normalize(
            glm::cross(corner[1].position - corner[0].position, corner[2].position - corner[0].position));
        for (auto& vertex : corner) {
            vertex.normal = face;
            faceted.indices.push_back(static_cast<std::uint32_t>(faceted.vertices.size()));
            faceted.vertices.push_back(vertex);
        }
    }
    Technique strong = displacedChecker(6);
    strong.displacement.scale = 0.2f;
    const Image split = renderWith(engine(), strong, Form::MultiTexture, faceted, kSeamCloseUp);
    save(split, "cracks-faceted");
    const std::size_t smoothCracks = uncoveredPixels(smooth), facetedCracks = uncoveredPixels(split);
    std::cout << "crack pixels: smooth torus " << smoothCracks << ", faceted torus " << facetedCracks << "\n";
    EXPECT_EQ(smoothCracks, 0u);
    EXPECT_GT(facetedCracks, 50u) << "the check must see the cracks split normals open";
}

// Distance from the drawn surface (a SURFACE_POSITION render) to the exact displaced surface: the flat
// tessellated triangles against the curved bumps, smaller at every higher level and, level for level, the
// same size in the tessellation and CPU forms, down to the floor that neither form removes: the base mesh's
// own flat triangles against the curved torus (48 segments: a chord error of about 0.004). Colours are
// clamped to [0, 1], so the model matrix puts the torus inside the unit cube, and renderedSurfaceDistance
// measures in the model's units.
TEST_F(Displacement, DrawnSurfaceApproachesTheExactOneWithTheLevel) {
    const SurfaceShape shape{.kind = AnalyticSurface::Torus, .size = 1.2, .minor = 0.5, .segments = 48};
    const MeshData torus = surfaceMesh(shape);
    const HeightFunction height = [](double u, double v) { return kScale * sineBumpsHeight(kCells, u, v); };
    const MeshData proxy =
        displaceMesh(torus, [](double u, double v) { return sineBumpsHeight(kCells, u, v); },
                     {.level = 8, .scale = kScale});
    const MeshView view = unitCubeView(kView, 2.0f);
    Technique undisplaced = showingPrimary(displacedChecker(0), PrimaryColor::SurfacePosition);
    const SurfaceDistance floor =
        renderedSurfaceDistance(renderWith(engine(), undisplaced, Form::MultiTexture, torus, view), torus,
                                view, shape, [](double, double) { return 0.0; });
    std::cout << "the base mesh against the undisplaced torus: max " << floor.max << " rms " << floor.rms
              << "\n";
    double previous = std::numeric_limits<double>::infinity(), first = 0.0;
    for (const int level : {1, 2, 4, 8}) {
        const Technique positions = showingPrimary(displacedChecker(level), PrimaryColor::SurfacePosition);
        const Image gpu = renderWith(engine(), positions, Form::MultiTexture, torus, view);
        const SurfaceDistance drawn = renderedSurfaceDistance(gpu, proxy, view, shape, height);
        Technique plain = positions;
        plain.displacement.tessellationLevel = 0;
        const MeshData displaced =
            displaceMesh(torus, [](double u, double v) { return sineBumpsHeight(kCells, u, v); },
                         {.level = level, .scale = kScale});
        const SurfaceDistance cpu = renderedSurfaceDistance(
            renderWith(engine(), plain, Form::MultiTexture, displaced, view), proxy, view, shape, height);
        std::cout << "level " << level << ": tessellated max " << drawn.max << " rms " << drawn.rms
                  << "; cpu max " << cpu.max << " rms " << cpu.rms << " (" << drawn.compared << " pixels)\n";
        EXPECT_GT(drawn.compared, 3000u);
        EXPECT_EQ(drawn.nonFinite, 0u);
        EXPECT_LT(drawn.rms, previous) << "level " << level;
        EXPECT_LT(drawn.rms, 2.0 * cpu.rms + 1e-4) << "level " << level;
        EXPECT_LT(cpu.rms, 2.0 * drawn.rms + 1e-4) << "level " << level;
        if (level == 1) first = drawn.rms;
        previous = drawn.rms;
    }
    EXPECT_GT(first, 1.15 * previous) << "the level removes the bumps' own error";
    EXPECT_LT(previous, 1.15 * floor.rms) << "at level 8 what is left is the base mesh's";
}

// A NaN height leaves its points where they were and flat; zero-length normals leave the surface
// undisplaced: no NaN pixel either way, and the rest still displaced.
TEST_F(Displacement, NaNHeightsAndZeroNormalsGiveNoNaN) {
    Technique nan = showingPrimary(displacedChecker(4), PrimaryColor::SurfaceNormal);
    nan.displacement.height = heightWithNaNRow("displacement", kCells);
    const MeshData torus = makeTorus(1.2f, 0.5f, 24, 12);
    const Image withNaN = renderWith(engine(), nan, Form::MultiTexture, torus);
    EXPECT_EQ(countNonFinite(withNaN), 0u);
    Technique flat = nan;
    flat.displacement.tessellationLevel = 0;
    const Image undisplaced = renderWith(engine(), flat, Form::MultiTexture, torus);
    EXPECT_GT(compare(withNaN, undisplaced).differing, 1000u) << "displaced where the height is a number";

    MeshData noNormals = torus;
    for (auto& vertex : noNormals.vertices)
        vertex.normal = glm::vec3(0.0f);
    const Technique positions = showingPrimary(displacedChecker(4), PrimaryColor::SurfacePosition);
    Technique flatPositions = positions;
    flatPositions.displacement.tessellationLevel = 0;
    const Image zeroNormals = renderWith(engine(), positions, Form::MultiTexture, noNormals);
    EXPECT_EQ(countNonFinite(zeroNormals), 0u);
    const Image base = renderWith(engine(), flatPositions, Form::MultiTexture, noNormals);
    EXPECT_LT(compare(zeroNormals, base).differing, 20u) << "without a normal the points stay where they are";
}

} // namespace
} // namespace texgraph::testing
