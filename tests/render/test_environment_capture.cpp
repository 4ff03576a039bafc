// Cube maps rendered from a scene. The scene is a room whose walls show their own world position (the
// SURFACE_POSITION primary colour), so the map a point sees is known in closed form: the texel of direction
// d holds where the ray from the point along d leaves the room. That checks every face's orientation and
// frustum, the object left out of its own capture, a mirror that reads the captured map, and probes blended
// with and without the parallax warp, against the map captured at the object's own position.
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "texgraph/cube_faces.hpp"
#include "texgraph/environment_sources.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/environment_capture.hpp"
#include "texgraph/gpu/sampler_cache.hpp"
#include "texgraph/reference_environment.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

// The room: the unit cube [0, 1]^3 seen from inside.
const glm::dvec3 kRoomMin(0.0), kRoomMax(1.0);

glm::dvec3 roomExit(const glm::dvec3& from, const glm::dvec3& direction) {
    const glm::dvec3 far = glm::max((kRoomMax - from) / direction, (kRoomMin - from) / direction);
    return from + std::min({far.x, far.y, far.z}) * direction;
}

// The cube map a point sees in the room, exactly (the texel centre's direction).
EnvironmentImages exactRoomMap(const glm::dvec3& from, int size) {
    EnvironmentImages map{.kind = EnvironmentMapKind::Cube, .layers = {}};
    for (int face = 0; face < 6; ++face) {
        Image image(size, size, 4, ColorSpace::Linear, Precision::F32);
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const glm::dvec3 d = cubeFacePoint(face, (x + 0.5) / size, (y + 0.5) / size);
                const glm::dvec3 exit = roomExit(from, d);
                for (int c = 0; c < 3; ++c)
                    image.at(x, y, c) = static_cast<float>(exit[c]);
                image.at(x, y, 3) = 1.0f;
            }
        map.layers.push_back(std::move(image));
    }
    return map;
}

// A technique that shows its primary colour: one stage that replaces with it.
Technique showingPrimary(const std::string& name, PrimaryColor primary, const glm::vec4& colour) {
    Stage stage;
    stage.texture = {.kind = TextureSource::Kind::Procedural, .procedural = {.size = 8}};
    stage.mode = EnvMode::Combine;
    stage.combine.rgb = {.function = CombineFunction::Replace, .sources = {{{SourceKind::PrimaryColor}}}};
    stage.combine.alpha = {.function = CombineFunction::Replace, .sources = {{{SourceKind::PrimaryColor}}}};
    return {.name = name, .stages = {stage}, .primary = primary, .material = {.diffuse = colour}};
}

class EnvironmentCaptureTest : public GpuTest {
protected:
    void SetUp() override {
        GpuTest::SetUp();
        samplers_ = std::make_unique<SamplerCache>(context());
        renderer_ = std::make_unique<TechniqueRenderer>(context(), shaders(), *samplers_);
        roomMesh_ = std::make_unique<GpuMesh>(context(), makeCubeCaptureBox());
        ballMesh_ = std::make_unique<GpuMesh>(context(), makeUvSphere(1.0f, 32, 16));
        roomPlan_ = compile(roomTechnique_, {}, context().capabilities());
        ballPlan_ = compile(ballTechnique_, {}, context().capabilities());
        room_ = {.name = "room",
                 .technique = &roomTechnique_,
                 .plan = &roomPlan_,
                 .draws = {{.mesh = roomMesh_.get(),
                            .model = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)),
                                                glm::vec3(0.5f))}},
                 .baseDir = {}};
    }
    void TearDown() override {
        renderer_.reset();
        roomMesh_.reset();
        ballMesh_.reset();
        samplers_.reset();
        GpuTest::TearDown();
    }

    // A small red ball at `center`: the object whose map is captured.
    SceneObject ball(const glm::vec3& center) const {
        return {.name = "ball",
                .technique = &ballTechnique_,
                .plan = &ballPlan_,
                .draws = {{.mesh = ballMesh_.get(),
                           .model = glm::scale(glm::translate(glm::mat4(1.0f), center), glm::vec3(0.1f))}},
                .baseDir = {}};
    }

    EnvironmentImages capture(std::span<const SceneObject> scene, const SceneObject* leftOut,
                              const glm::vec3& center, int size) {
        const GpuEnvironment cube(context(), EnvironmentMapKind::Cube, size, TargetFormat::Rgba32F);
        captureEnvironment(*renderer_, scene, leftOut, {.clearColor = {0, 0, 0, 1}}, center, cube);
        return cube.readback(context());
    }

    Technique roomTechnique_ = showingPrimary("room", PrimaryColor::SurfacePosition, glm::vec4(1.0f));
    Technique ballTechnique_ = showingPrimary("ball", PrimaryColor::Material, {1.0f, 0.0f, 0.0f, 1.0f});
    Plan roomPlan_, ballPlan_;
    SceneObject room_;
    std::unique_ptr<SamplerCache> samplers_;
    std::unique_ptr<TechniqueRenderer> renderer_;
    std::unique_ptr<GpuMesh> roomMesh_, ballMesh_;
};

TEST_F(EnvironmentCaptureTest, EachFaceSeesTheRoomInItsOwnDirection) {
    for (const glm::vec3 center : {glm::vec3(0.5f), glm::vec3(0.3f, 0.6f, 0.45f)}) {
        const EnvironmentImages captured = capture(std::span(&room_, 1), nullptr, center, 32);
        const EnvironmentImages exact = exactRoomMap(glm::dvec3(center), 32);
        for (int face = 0; face < 6; ++face) {
            const ImageStats stats = compareImages(captured.layers[static_cast<std::size_t>(face)],
                                                   exact.layers[static_cast<std::size_t>(face)], {});
            std::cout << "face " << face << " from (" << center.x << ", " << center.y << ", " << center.z
                      << "): " << stats.describe() << "\n";
            // The position is interpolated across each wall's two triangles, exactly up to float rounding;
            // a face turned or mirrored would be off by up to the room's size.
            EXPECT_LT(stats.max, 0.002) << "face " << face;
        }
    }
}

TEST_F(EnvironmentCaptureTest, TheObjectIsLeftOutOfItsOwnCapture) {
    const glm::vec3 center(0.5f, 0.4f, 0.5f);
    const std::vector<SceneObject> scene{room_, ball(center)};
    const EnvironmentImages without = capture(scene, &scene[1], center, 16);
    const EnvironmentImages with = capture(scene, nullptr, center, 16);
    const EnvironmentImages exact = exactRoomMap(glm::dvec3(center), 16);
    std::size_t red = 0, texels = 0;
    for (int face = 0; face < 6; ++face) {
        const auto f = static_cast<std::size_t>(face);
        EXPECT_LT(compareImages(without.layers[f], exact.layers[f], {}).max, 0.002);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x, ++texels)
                if (with.layers[f].at(x, y, 0) == 1.0f && with.layers[f].at(x, y, 1) == 0.0f) ++red;
    }
    std::cout << "with the ball in its own capture, " << red << " of " << texels << " texels are the ball\n";
    EXPECT_EQ(red, texels) << "from inside the ball, every direction sees the ball";
}

// A mirror ball at the room's centre whose stage reads the scene's map (ENV_CUBE from SCENE): every pixel
// shows the room where the reflected ray from the centre meets it, the environment-map approximation (the
// map is what the centre sees), up to filtering across the cube's edges.
TEST_F(EnvironmentCaptureTest, AMirrorReadsTheCapturedMap) {
    const glm::vec3 center(0.5f);
    const GpuEnvironment cube(context(), EnvironmentMapKind::Cube, 64, TargetFormat::Rgba32F);
    captureEnvironment(*renderer_, std::span(&room_, 1), nullptr, {.clearColor = {0, 0, 0, 1}}, center, cube);
    Stage stage;
    stage.texture = {.kind = TextureSource::Kind::Environment,
                     .environment = {.map = EnvironmentMapKind::Cube, .from = EnvironmentOrigin::Scene},
                     .colorSpace = ColorSpace::Linear,
                     .mipmaps = false};
    stage.sampler = SamplerDesc::bilinear(Wrap::ClampToEdge);
    stage.texCoord = {.source = TexCoordSource::EnvironmentCube, .evaluation = Evaluation::PerPixel};
    const Technique mirror{.name = "mirror", .stages = {stage}};
    const MeshData ballMesh = makeUvSphere(1.0f, 64, 32);
    const GpuMesh gpuBall(context(), ballMesh);
    const MeshView view{.model = glm::scale(glm::translate(glm::mat4(1.0f), center), glm::vec3(0.25f)),
                        .camera = {.eye = {0.6f, -0.9f, 0.8f}, .target = center, .fovYDegrees = 30.0f},
                        .width = 128,
                        .height = 128};
    const RenderTarget output(context(), {.width = 128, .height = 128, .format = TargetFormat::Rgba32F});
    const TechniqueDraw draw{.mesh = &gpuBall, .model = view.model};
    for (const Form form : {Form::MultiTexture, Form::MultiPass}) {
        const Plan plan = compile(mirror, {.form = form, .intermediate = IntermediatePrecision::Rgba32F},
                                  context().capabilities());
        renderer_->render(plan, mirror, std::span(&draw, 1),
                          {.camera = view.camera, .sceneEnvironment = cube.view()}, output);
        const Image image = readback(context(), output);
        saveForViewing(image, "environment-capture", std::string("mirror-") + std::string(formName(form)));
        const MirrorError error = compareMirrorWithExact(
            image, ballMesh, view, [&](const glm::dvec3& r) { return roomExit(glm::dvec3(center), r); });
        std::cout << formName(form) << ": RMS " << error.rms << "/255, max " << error.max << "/255 over "
                  << error.compared << " pixels (spread " << error.spread << "/255)\n";
        EXPECT_GT(error.compared, 5000u);
        EXPECT_GT(error.spread, 30.0);
        EXPECT_LT(error.rms, 1.0);
    }
    // Without the map in the frame, the stage's source is missing: an error, not a black mirror.
    const Plan plan = compile(mirror, {}, context().capabilities());
    EXPECT_THROW(renderer_->render(plan, mirror, std::span(&draw, 1), {.camera = view.camera}, output),
                 Error);
}

// The room's probes along x, and the map of a point between them blended from the two nearest, with and
// without the parallax warp (the proxy box is the room itself), against the map captured at the point.
TEST_F(EnvironmentCaptureTest, ProbesBlendTowardsTheMapAtTheObject) {
    constexpr int kSize = 32;
    const std::vector<glm::vec3> probes{{0.2f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, {0.8f, 0.5f, 0.5f}};
    std::vector<std::unique_ptr<GpuEnvironment>> probeMaps;
    for (const glm::vec3& probe : probes) {
        probeMaps.push_back(std::make_unique<GpuEnvironment>(context(), EnvironmentMapKind::Cube, kSize,
                                                             TargetFormat::Rgba32F));
        captureEnvironment(*renderer_, std::span(&room_, 1), nullptr, {.clearColor = {0, 0, 0, 1}}, probe,
                           *probeMaps.back());
    }
    EnvironmentConverter converter(context(), shaders(), *samplers_);
    const GpuEnvironment blended(context(), EnvironmentMapKind::Cube, kSize, TargetFormat::Rgba32F);
    double worstPlain = 0.0, worstWarped = 0.0;
    std::cout << "x      plain RMS   warped RMS  (against the map captured at x)\n";
    for (const float x : {0.2f, 0.275f, 0.35f, 0.425f, 0.5f, 0.65f, 0.8f}) {
        const glm::vec3 at(x, 0.5f, 0.5f);
        const EnvironmentImages own = capture(std::span(&room_, 1), nullptr, at, kSize);
        const ProbeWeights weights = probeWeights(probes, at);
        EnvironmentBlend blend;
        ProbeWarp warp{.target = at, .boxMin = glm::vec3(0.0f), .boxMax = glm::vec3(1.0f)};
        for (std::size_t i = 0; i < weights.probes.size(); ++i) {
            blend.sources.push_back(probeMaps[weights.probes[i]]->view());
            blend.weights.push_back(weights.weights[i]);
            warp.probes[i] = probes[weights.probes[i]];
        }
        converter.blend(blend, blended, 1);
        const EnvironmentDifference plain = compareEnvironments(blended.readback(context()), own);
        blend.warp = warp;
        converter.blend(blend, blended, 1);
        const EnvironmentDifference warped = compareEnvironments(blended.readback(context()), own);
        std::cout << x << "  " << plain.rms << "  " << warped.rms << "\n";
        const bool atProbe = weights.probes.size() == 1;
        if (atProbe) EXPECT_LT(plain.rms, 1e-4) << "at a probe the blend is that probe";
        worstPlain = std::max(worstPlain, plain.rms);
        worstWarped = std::max(worstWarped, warped.rms);
    }
    // Unwarped, a probe shows the room from the wrong point: walls shift by the distance to the probe.
    EXPECT_GT(worstPlain, 0.01);
    // Warped onto the true room, what remains is bilinear filtering of the probes' texels.
    EXPECT_LT(worstWarped, 0.2 * worstPlain);
}

} // namespace
} // namespace texgraph::testing
