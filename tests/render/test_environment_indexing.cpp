// A mirror sphere reflecting a closed-form environment through each 2D environment map (sphere, lat/long, and
// the two paraboloids as two texture units), per pixel and per vertex: every pixel is compared with the
// exact radiance in its reflected direction, worked out on the CPU from the same view. The maps are made by
// makeEnvironmentImages and read bilinearly, so the error is the representation's own plus filtering.
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "mesh_render.hpp"
#include "texgraph/environment_map.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/reference_environment.hpp"

#include <filesystem>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;

// The closed-form environment within [0, 1], so that a colour target keeps it: the sun saturates.
glm::dvec3 environment(const glm::dvec3& direction) {
    return glm::clamp(proceduralEnvironment(direction), 0.0, 1.0);
}

const MeshView kView{
    .camera = {.eye = {0.4f, -3.4f, 1.2f}, .target = {0.0f, 0.0f, 0.0f}, .fovYDegrees = 40.0f},
    .width = 160,
    .height = 160};

Stage environmentStage(const fs::path& file, TexCoordSource source, Evaluation evaluation, EnvMode mode,
                       bool mipmaps = false) {
    Stage stage;
    stage.texture = {.kind = TextureSource::Kind::File,
                     .path = file.string(),
                     .colorSpace = ColorSpace::Linear,
                     .mipmaps = mipmaps};
    stage.sampler =
        mipmaps ? SamplerDesc::trilinear(Wrap::ClampToEdge) : SamplerDesc::bilinear(Wrap::ClampToEdge);
    if (source == TexCoordSource::EnvironmentLatLong) stage.sampler.wrapU = Wrap::Repeat; // around the seam
    stage.texCoord.source = source;
    stage.texCoord.evaluation = evaluation;
    stage.mode = mode;
    return stage;
}

// The technique that shows `kind`'s map of the environment on a mirror: one unit, or for the paraboloids the
// back map replaced by the front one where the front map's alpha (its disc) says.
Technique mirror(EnvironmentMapKind kind, int size, Evaluation evaluation, bool mipmaps = false) {
    const EnvironmentImages map = makeEnvironmentImages(kind, size, environment);
    const fs::path dir = fs::path(TEXGRAPH_TEST_OUTPUT_DIR) / "environment-indexing";
    fs::create_directories(dir);
    std::vector<fs::path> files;
    for (std::size_t layer = 0; layer < map.layers.size(); ++layer) {
        files.push_back(dir / (std::string(environmentMapKindName(kind)) + "-" + std::to_string(size) + "-" +
                               std::to_string(layer) + ".exr"));
        writeImage(files.back().string(), map.layers[layer]);
    }
    Technique technique{.name = std::string(environmentMapKindName(kind)) + " mirror"};
    switch (kind) {
    case EnvironmentMapKind::Sphere:
        technique.stages = {
            environmentStage(files[0], TexCoordSource::EnvironmentSphere, evaluation, EnvMode::Replace)};
        break;
    case EnvironmentMapKind::LatLong:
        technique.stages = {environmentStage(files[0], TexCoordSource::EnvironmentLatLong, evaluation,
                                             EnvMode::Replace, mipmaps)};
        break;
    case EnvironmentMapKind::DualParaboloid:
        // The back map as RGB (alpha 1: the result is opaque), the front one as RGBA: DECAL lays it over the
        // back map by its alpha, 1 on its disc and 0 beyond.
        technique.stages = {environmentStage(files[1], TexCoordSource::EnvironmentParaboloidBack, evaluation,
                                             EnvMode::Replace),
                            environmentStage(files[0], TexCoordSource::EnvironmentParaboloidFront, evaluation,
                                             EnvMode::Decal)};
        technique.stages[0].texture.baseFormat = BaseFormat::Rgb;
        break;
    case EnvironmentMapKind::Cube:
        throw std::logic_error("cube maps are sampled from cube-map passes");
    }
    return technique;
}

MirrorError compareWithExact(const Image& rendered, const MeshData& mesh, const MeshView& view,
                             const std::function<bool(const glm::dvec3&)>& only = {}) {
    return compareMirrorWithExact(rendered, mesh, view, environment, only);
}

TEST_F(GpuTest, EachEnvironmentMapReflectsTheExactEnvironmentPerPixel) {
    const MeshData sphere = makeUvSphere(1.0f, 96, 48);
    for (const EnvironmentMapKind kind :
         {EnvironmentMapKind::Sphere, EnvironmentMapKind::LatLong, EnvironmentMapKind::DualParaboloid}) {
        double previous = 1e9;
        for (const int size : {64, 128, 256}) {
            const Technique technique = mirror(kind, size, Evaluation::PerPixel);
            for (const Form form : {Form::MultiTexture, Form::MultiPass}) {
                const Image image = renderTechniqueMesh(engine(), technique, form,
                                                        IntermediatePrecision::Rgba32F, sphere, kView);
                const MirrorError error = compareWithExact(image, sphere, kView);
                const std::string name = std::string(environmentMapKindName(kind)) + "-" +
                                         std::to_string(size) + "-" + std::string(formName(form));
                saveForViewing(image, "environment-indexing", name);
                std::cout << name << ": RMS " << error.rms << "/255, max " << error.max << "/255 over "
                          << error.compared << " pixels (the image's own spread " << error.spread
                          << "/255)\n";
                EXPECT_GT(error.compared, 10000u);
                EXPECT_GT(error.spread, 30.0) << "a varied picture, not a flat one";
                if (size == 256) EXPECT_LT(error.rms, 0.2 * error.spread) << name;
                if (form == Form::MultiTexture) {
                    EXPECT_LT(error.rms, previous) << name << ": finer maps come closer";
                    previous = error.rms;
                }
            }
        }
    }
}

// A cube map made by the renderer from an environment source (the closed-form environment at three sizes) and
// indexed by ENV_CUBE: Vulkan's seamless cube sampling against the exact radiance, in both forms.
TEST_F(GpuTest, AnEnvironmentCubeMapReflectsTheExactEnvironment) {
    const MeshData sphere = makeUvSphere(1.0f, 96, 48);
    double previous = 1e9;
    for (const int size : {32, 64, 128}) {
        Stage stage;
        stage.texture = {.kind = TextureSource::Kind::Environment,
                         .environment = {.map = EnvironmentMapKind::Cube, .size = size},
                         .colorSpace = ColorSpace::Linear,
                         .mipmaps = false};
        stage.sampler = SamplerDesc::bilinear(Wrap::ClampToEdge);
        stage.texCoord.source = TexCoordSource::EnvironmentCube;
        stage.texCoord.evaluation = Evaluation::PerPixel;
        stage.mode = EnvMode::Replace;
        const Technique technique{.name = "cube mirror", .stages = {stage}};
        for (const Form form : {Form::MultiTexture, Form::MultiPass}) {
            const Image image =
                renderTechniqueMesh(engine(), technique, form, IntermediatePrecision::Rgba32F, sphere, kView);
            const MirrorError error = compareWithExact(image, sphere, kView);
            const std::string name = "CUBE-" + std::to_string(size) + "-" + std::string(formName(form));
            saveForViewing(image, "environment-indexing", name);
            std::cout << name << ": RMS " << error.rms << "/255, max " << error.max << "/255 over "
                      << error.compared << " pixels\n";
            EXPECT_GT(error.spread, 30.0);
            if (form == Form::MultiTexture) {
                EXPECT_LT(error.rms, previous) << name;
                previous = error.rms;
            }
        }
    }
    EXPECT_LT(previous, 10.0) << "at 128 texels per face (lat/long at 128 wide rows: 12.5)";
}

// Coordinates made only at the vertices and interpolated: the lecture's question of what goes wrong.
// Lat/long's s jumps from 1 to 0 across the seam and the paraboloids switch maps inside a triangle, so
// triangles that straddle them interpolate across the whole map, and near lat/long's poles s swings from
// vertex to vertex: per vertex is further from the exact reflection than per pixel in every map (measured on
// a 48 x 24 sphere at 128: sphere map 21.6 against 17.4/255 RMS, lat/long 18.4 against 12.6, paraboloids 25.9
// against 14.8).
TEST_F(GpuTest, PerVertexEnvironmentCoordinatesBreakAcrossSeams) {
    const MeshData sphere = makeUvSphere(1.0f, 48, 24);
    for (const EnvironmentMapKind kind :
         {EnvironmentMapKind::Sphere, EnvironmentMapKind::LatLong, EnvironmentMapKind::DualParaboloid}) {
        MirrorError error[2];
        for (const Evaluation evaluation : {Evaluation::PerPixel, Evaluation::PerVertex}) {
            const Image image =
                renderTechniqueMesh(engine(), mirror(kind, 128, evaluation), Form::MultiTexture,
                                    IntermediatePrecision::Rgba32F, sphere, kView);
            saveForViewing(image, "environment-indexing",
                           std::string(environmentMapKindName(kind)) + "-" +
                               (evaluation == Evaluation::PerVertex ? "per-vertex" : "per-pixel"));
            error[evaluation == Evaluation::PerVertex] = compareWithExact(image, sphere, kView);
        }
        std::cout << environmentMapKindName(kind) << ": per pixel RMS " << error[0].rms << "/255, per vertex "
                  << error[1].rms << "/255\n";
        EXPECT_GT(error[1].rms, error[0].rms) << environmentMapKindName(kind);
    }
}

// Lat/long with mip levels, per pixel. Across the seam s jumps from 1 to 0, and towards the poles a pixel's
// step in s grows without bound; a level picked from those derivatives is the coarsest, a blurred line down
// the seam and a blurred disc at each pole. The engine supplies the gradients instead (s's step the short way
// round, and no larger than the pixel's angle as a share of the full turn): along the seam and near the poles
// the mirror is as close to the exact reflection as anywhere else.
TEST_F(GpuTest, LatLongMipLevelsStayRightAcrossTheSeamAndAtThePoles) {
    const MeshData sphere = makeUvSphere(1.0f, 96, 48);
    // The camera at -x: the middle of the sphere reflects -x, where the seam is, and its top the +z pole.
    const MeshView view{
        .camera = {.eye = {-3.4f, 0.3f, 1.0f}, .target = {0.0f, 0.0f, 0.0f}, .fovYDegrees = 40.0f},
        .width = 160,
        .height = 160};
    const Technique technique = mirror(EnvironmentMapKind::LatLong, 256, Evaluation::PerPixel, true);
    const Image image = renderTechniqueMesh(engine(), technique, Form::MultiTexture,
                                            IntermediatePrecision::Rgba32F, sphere, view);
    saveForViewing(image, "environment-indexing", "LAT_LONG-mipmapped-seam");
    // The seam is also one of the environment's dark meridians (every 30 degrees), so it is compared with
    // the strips along its neighbours at +-150 degrees, of the same width, and the poles with the rest.
    auto nearMeridian = [](double degrees) {
        return [degrees](const glm::dvec3& r) {
            const glm::dvec3 d = glm::normalize(r);
            const double azimuth = std::atan2(d.y, d.x), meridian = glm::radians(degrees);
            const double apart = std::abs(std::remainder(azimuth - meridian, 2.0 * glm::pi<double>()));
            return apart < 0.03 && std::abs(d.z) < 0.9;
        };
    };
    const MirrorError seam = compareWithExact(image, sphere, view, nearMeridian(180.0));
    const MirrorError left = compareWithExact(image, sphere, view, nearMeridian(150.0));
    const MirrorError right = compareWithExact(image, sphere, view, nearMeridian(-150.0));
    const MirrorError poles = compareWithExact(
        image, sphere, view, [](const glm::dvec3& r) { return std::abs(glm::normalize(r).z) > 0.97; });
    const MirrorError elsewhere = compareWithExact(
        image, sphere, view, [](const glm::dvec3& r) { return std::abs(glm::normalize(r).z) <= 0.97; });
    const double neighbours = std::max(left.rms, right.rms);
    std::cout << "trilinear lat/long at 256: along the seam RMS " << seam.rms << "/255 (" << seam.compared
              << " pixels), along the meridians at +-150 degrees " << left.rms << " and " << right.rms
              << "/255; near the poles " << poles.rms << "/255 (" << poles.compared << "), elsewhere "
              << elsewhere.rms << "/255\n";
    EXPECT_GT(seam.compared, 40u);
    EXPECT_GT(std::min(left.compared, right.compared), 40u);
    EXPECT_GT(poles.compared, 40u);
    // With the implicit level the seam measured 63.5/255 and the poles 33.0/255.
    EXPECT_LT(seam.rms, 1.25 * neighbours);
    EXPECT_LT(poles.rms, 1.25 * elsewhere.rms);
}

} // namespace
} // namespace texgraph::testing
