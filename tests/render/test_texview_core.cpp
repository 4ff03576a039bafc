// texgraph-view on small glTF scenes written here, so that none of this needs ../shared: the scene analysis
// as --explain reports it (dropped features, unused images never decoded), closed-form shading results under
// a uniform sky, blending order, the file's cameras, extensions and usage errors.
#include "image_compare.hpp"
#include "quad_scene.hpp"
#include "run_program.hpp"
#include "texgraph/image_io.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Result {
    ProgramResult run;
    Image image; // linear (EXR)
};

Result view(const fs::path& scene, std::vector<std::string> arguments, const std::string& size = "64x64") {
    const fs::path out = scene.parent_path() / "view.exr";
    fs::remove(out);
    arguments.insert(arguments.begin(), {scene.string(), "--out", out.string(), "--size", size});
    Result result;
    result.run = runProgram("texgraph-view", arguments, {{"TEXGRAPH_VALIDATION", "1"}});
    if (result.run.exitCode == 0) result.image = readImage(out, ColorSpace::Linear);
    for (const char* bad : {"Validation Error", "Validation Warning", "VUID-"})
        EXPECT_EQ(result.run.output.find(bad), std::string::npos) << result.run.output;
    return result;
}

glm::vec3 centre(const Image& image) {
    glm::vec3 sum(0.0f);
    for (int y = image.height / 2 - 2; y < image.height / 2 + 2; ++y)
        for (int x = image.width / 2 - 2; x < image.width / 2 + 2; ++x)
            sum += glm::vec3(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
    return sum / 16.0f;
}

TEST(TexviewCore, ExplainNamesVariantsDroppedFeaturesAndUndecodedImages) {
    const auto dir = freshOutputDirectory("texview-explain");
    writeSolidImage(dir / "base.png", {1, 0.5f, 0, 1});
    writeSolidImage(dir / "normal.png", {0.5f, 0.5f, 1, 1});
    writeSolidImage(dir / "unused.png", {0, 0, 1, 1});
    QuadScene scene;
    scene.images = {{{"uri", "base.png"}}, {{"uri", "normal.png"}}, {{"uri", "unused.png"}}};
    scene.textures = {{{"source", 0}}, {{"source", 1}}, {{"source", 2}}};
    scene.materials = {
        {{"name", "mapped"},
         {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}},
         {"normalTexture", {{"index", 1}, {"texCoord", 1}}}}, // the quads have no TEXCOORD_1
        {{"name", "glass"},
         {"alphaMode", "BLEND"},
         {"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.5}}}}},
        {{"name", "unused"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 2}}}}}}};
    scene.quads = {{0, {-1.2f, 0, 0}}, {0, {1.2f, 0, 0}}, {1, {0, 0, 0.5f}}};
    const auto file = writeQuadScene(dir, scene);
    const auto result = view(file, {"--explain"});
    ASSERT_EQ(result.run.exitCode, 0) << result.run.output;
    const std::string& text = result.run.output;
    for (const char* expected : {
             "variant 0: pbr baseColor, 2 primitives",
             "variant 1: pbr untextured+BLEND, 1 primitive",
             "normalTexture dropped: it reads TEXCOORD_1, which the mesh does not have",
             "pass 1: blended, 1 primitive sorted back to front",
             "texture 1 (image 1): not loaded, no drawn variant reads it",
             "texture 2 (image 2): not loaded, no drawn variant reads it",
             "image 0 (base.png): decoded once, as sRGB colour, with its mip chain; 8 x 8, 4 channels",
             "1 image of 3 decoded",
         })
        EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
    EXPECT_EQ(text.find("variant 2"), std::string::npos) << "the unused material makes no variant\n" << text;
    EXPECT_NE(text.find("(2 techniques, 2 shader variants, 1 textures with 4 levels, 1 of 3 images decoded)"),
              std::string::npos)
        << text;
}

// A sampler whose minification filter has no mip mode reads level 0 only, so its image gets no chain; one
// that filters between mips gets the full chain (8x8: four levels).
TEST(TexviewCore, OnlyImagesASamplerFiltersBetweenMipsGetAChain) {
    const auto dir = freshOutputDirectory("texview-levels");
    writeSolidImage(dir / "flat.png", {1, 0.5f, 0, 1});
    writeSolidImage(dir / "mipmapped.png", {0, 0.5f, 1, 1});
    QuadScene scene;
    scene.images = {{{"uri", "flat.png"}}, {{"uri", "mipmapped.png"}}};
    scene.textures = {{{"source", 0}, {"sampler", 0}}, {{"source", 1}, {"sampler", 1}}};
    scene.extra["samplers"] = {{{"magFilter", 9729}, {"minFilter", 9729}},
                               {{"magFilter", 9729}, {"minFilter", 9987}}};
    scene.materials = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}},
                        {"emissiveTexture", {{"index", 1}}},
                        {"emissiveFactor", {1, 1, 1}}}};
    scene.quads = {{0, {0, 0, 0}}};
    const auto result = view(writeQuadScene(dir, scene), {"--explain"});
    ASSERT_EQ(result.run.exitCode, 0) << result.run.output;
    const std::string& text = result.run.output;
    for (const char* expected : {
             "image 0 (flat.png): decoded once, as sRGB colour, level 0 only",
             "image 1 (mipmapped.png): decoded once, as sRGB colour, with its mip chain",
             "(1 techniques, 1 shader variants, 2 textures with 5 levels, 2 of 2 images decoded)",
         })
        EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
}

// --explain gives each material's factors, and names what the viewer leaves out of it: an extension it does
// not implement and the textures that extension would read, which are then not decoded.
TEST(TexviewCore, ExplainGivesMaterialFactorsAndWhatIsNotImplemented) {
    const auto dir = freshOutputDirectory("texview-explain-materials");
    writeSolidImage(dir / "coat.png", {1, 1, 1, 1});
    QuadScene scene;
    scene.images = {{{"uri", "coat.png"}}};
    scene.textures = {{{"source", 0}}};
    scene.materials = {{{"name", "coated"},
                        {"alphaMode", "MASK"},
                        {"alphaCutoff", 0.25},
                        {"pbrMetallicRoughness", {{"metallicFactor", 0.25}, {"roughnessFactor", 0.75}}},
                        {"extensions",
                         {{"KHR_materials_iridescence",
                           {{"iridescenceFactor", 1.0}, {"iridescenceTexture", {{"index", 0}}}}}}}}};
    scene.quads = {{0, {0, 0, 0}}};
    scene.extra = {{"extensionsUsed", {"KHR_materials_iridescence"}}};
    const auto result = view(writeQuadScene(dir, scene), {"--explain"});
    ASSERT_EQ(result.run.exitCode, 0) << result.run.output;
    const std::string& text = result.run.output;
    for (const char* expected : {
             "material 0 \"coated\": baseColorFactor (1, 1, 1, 1), metallic 0.25, roughness 0.75, emissive "
             "(0, 0, 0), "
             "normal scale 1, occlusion strength 1, MASK at 0.25",
             "  KHR_materials_iridescence is not implemented: iridescenceTexture not loaded",
             "0 images of 1 decoded",
         })
        EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
}

// --report names every step to the first image and the steady frame; --progress-after 0 shows the load's
// progress however quick it is, and ends it with the time the load took.
TEST(TexviewCore, ReportAndProgressNameEveryStep) {
    const auto dir = freshOutputDirectory("texview-report");
    const QuadScene scene = texturedQuadScene(dir);
    const auto result = view(writeQuadScene(dir, scene), {"--report", "--progress-after", "0"});
    ASSERT_EQ(result.run.exitCode, 0) << result.run.output;
    const std::string& text = result.run.output;
    for (const char* expected :
         {"scene.gltf: load ", "scene.gltf: environment ", "scene.gltf: device ", "scene.gltf: upload ",
          "scene.gltf: compile ", "scene.gltf: first frame ", "scene.gltf: write ", "to the first image ",
          "steady frame ", "scene.gltf: loaded in "})
        EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
    EXPECT_EQ(view(writeQuadScene(dir, scene), {}).run.output.find("loaded in"), std::string::npos)
        << "a load quicker than a second shows no progress by default";
}

// The white furnace: under a sky of uniform radiance L a white surface reflects exactly L, whatever its
// roughness and metalness. A dielectric's diffuse layer takes what its specular lobe leaves; a metal's
// single scattering loses energy on rough surfaces (0.162 of 0.5 at roughness 1 before the
// multiple-scattering term), which the multiple-scattering term returns. Within 1 %.
TEST(TexviewCore, WhiteFurnaceReflectsTheSkyAtEveryRoughness) {
    const auto dir = freshOutputDirectory("texview-furnace");
    const auto sky = writeUniformSky(dir, 0.5f);
    for (const double metallic : {0.0, 1.0})
        for (const double roughness : {0.0, 0.25, 0.5, 0.75, 1.0}) {
            QuadScene scene;
            scene.materials = {
                {{"pbrMetallicRoughness", {{"metallicFactor", metallic}, {"roughnessFactor", roughness}}}}};
            scene.quads = {{0, {0, 0, 0}}};
            const std::string name = "m" + std::to_string(static_cast<int>(metallic)) + "-r" +
                                     std::to_string(static_cast<int>(roughness * 100));
            const auto result = view(writeQuadScene(dir / name, scene), {"--env", sky.string()});
            ASSERT_EQ(result.run.exitCode, 0) << result.run.output;
            const glm::vec3 colour = centre(result.image);
            std::cout << "white, metallic " << metallic << ", roughness " << roughness << ": " << colour.r
                      << " (sky 0.5)\n";
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(colour[c], 0.5f, 0.005f)
                    << "metallic " << metallic << ", roughness " << roughness;
        }
}

// --technique: a technique file replaces a material's technique (a flat colour, REPLACE of a one-colour
// checker, which the quad then shows whatever the environment), or extends it (the file's MODULATE by a
// constant halves the material's unlit colour); by name or index. A file with an error fails with the file
// and the JSON path, an unknown material with the scene's material names, and neither writes an image.
TEST(TexviewCore, TechniqueFilesReplaceOrExtendAMaterial) {
    const auto dir = freshOutputDirectory("texview-technique");
    QuadScene scene;
    scene.materials = {{{"name", "plain"},
                        {"extensions", {{"KHR_materials_unlit", json::object()}}},
                        {"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.6, 0.4, 1.0}}}}}};
    scene.quads = {{0, {0, 0, 0}}};
    scene.extra = {{"extensionsUsed", {"KHR_materials_unlit"}}};
    const auto file = writeQuadScene(dir, scene);
    const auto write = [&](const std::string& name, const json& technique) {
        std::ofstream(dir / name) << technique.dump(2);
        return (dir / name).string();
    };
    const json flat = {{"stages",
                        {{{"texture",
                           {{"procedural",
                             {{"kind", "CHECKER"},
                              {"size", 2},
                              {"cells", 1},
                              {"colorA", {0.25, 0.5, 0.75, 1}},
                              {"colorB", {0.25, 0.5, 0.75, 1}}}},
                            {"colorSpace", "linear"}}},
                          {"mode", "REPLACE"}}}}};
    const json half = {
        {"stages",
         {{{"mode", "COMBINE"},
           {"combine",
            {{"rgb", {{"function", "MODULATE"}, {"sources", {"PREVIOUS", "CONSTANT", "CONSTANT"}}}}}},
           {"constant", {0.5, 0.5, 0.5, 1}}}}}};
    const auto replaced = view(file, {"--technique", "plain=" + write("flat.json", flat)});
    ASSERT_EQ(replaced.run.exitCode, 0) << replaced.run.output;
    const glm::vec3 a = centre(replaced.image);
    // The procedural texture holds 8-bit texels: within a step.
    EXPECT_NEAR(a.r, 0.25f, 1.0f / 255.0f);
    EXPECT_NEAR(a.g, 0.5f, 1.0f / 255.0f);
    EXPECT_NEAR(a.b, 0.75f, 1.0f / 255.0f);
    const auto extended = view(file, {"--technique", "0+=" + write("half.json", half)});
    ASSERT_EQ(extended.run.exitCode, 0) << extended.run.output;
    const glm::vec3 b = centre(extended.image);
    EXPECT_NEAR(b.r, 0.4f, 2e-3f);
    EXPECT_NEAR(b.g, 0.3f, 2e-3f);
    EXPECT_NEAR(b.b, 0.2f, 2e-3f);

    const fs::path out = dir / "view.exr";
    const auto bad =
        view(file, {"--technique", "plain=" + write("bad.json", {{"stages", {{{"mode", "MODULTE"}}}}})});
    EXPECT_NE(bad.run.exitCode, 0);
    EXPECT_NE(bad.run.output.find("bad.json: stages[0].mode"), std::string::npos) << bad.run.output;
    EXPECT_FALSE(fs::exists(out));
    const auto unknown = view(file, {"--technique", "wood=" + (dir / "flat.json").string()});
    EXPECT_NE(unknown.run.exitCode, 0);
    EXPECT_NE(unknown.run.output.find("no material named or numbered \"wood\" (materials: 0 \"plain\")"),
              std::string::npos)
        << unknown.run.output;
    EXPECT_FALSE(fs::exists(out));
}

// Two half-transparent unlit quads, the near one first in the file: sorted back to front, the far one is
// blended first. With the clear colour 0.1: far = 0.5 blue + 0.5 * 0.1, then near = 0.5 red + 0.5 far.
TEST(TexviewCore, BlendedPrimitivesAreDrawnBackToFront) {
    const auto dir = freshOutputDirectory("texview-blend");
    QuadScene scene;
    const json unlit = {{"KHR_materials_unlit", json::object()}};
    scene.materials = {{{"alphaMode", "BLEND"},
                        {"extensions", unlit},
                        {"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0, 0.5}}}}},
                       {{"alphaMode", "BLEND"},
                        {"extensions", unlit},
                        {"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 1, 0.5}}}}}};
    scene.quads = {{0, {0, 0, 0.5f}}, {1, {0, 0, -0.5f}}};
    scene.extra = {{"extensionsUsed", {"KHR_materials_unlit"}}};
    const auto result = view(writeQuadScene(dir, scene), {});
    ASSERT_EQ(result.run.exitCode, 0) << result.run.output;
    const glm::vec3 c = centre(result.image);
    EXPECT_NEAR(c.r, 0.525f, 0.002f);
    EXPECT_NEAR(c.g, 0.025f, 0.002f);
    EXPECT_NEAR(c.b, 0.275f, 0.002f);
}

TEST(TexviewCore, BaseColorDebugViewShowsTheFactor) {
    const auto dir = freshOutputDirectory("texview-debug");
    QuadScene scene;
    scene.materials = {{{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.25, 1.0, 1.0}}}}}};
    scene.quads = {{0, {0, 0, 0}}};
    const auto result = view(writeQuadScene(dir, scene), {"--debug-view", "base-color"});
    ASSERT_EQ(result.run.exitCode, 0) << result.run.output;
    const glm::vec3 c = centre(result.image);
    EXPECT_NEAR(c.r, 0.5f, 1e-5f);
    EXPECT_NEAR(c.g, 0.25f, 1e-5f);
    EXPECT_NEAR(c.b, 1.0f, 1e-5f);
}

// Each debug view shows its input of the material, through its own technique: metalness and roughness are
// the texture's B and G (linear bytes) times the factors, occlusion its R, emission the factor, the quad's
// normal (facing the camera, +z) as 0.5 n + 0.5, and its UV set at the centre (0.5, 0.5).
TEST(TexviewCore, EveryDebugViewShowsItsInput) {
    const auto dir = freshOutputDirectory("texview-debug-views");
    writeSolidImage(dir / "mr.png", {0.5f, 0.25f, 0.75f, 1.0f});
    QuadScene scene;
    scene.images = {{{"uri", "mr.png"}}};
    scene.textures = {{{"source", 0}}};
    scene.materials = {
        {{"pbrMetallicRoughness",
          {{"metallicRoughnessTexture", {{"index", 0}}}, {"metallicFactor", 0.8}, {"roughnessFactor", 0.5}}},
         {"occlusionTexture", {{"index", 0}}},
         {"emissiveFactor", {0.2, 0.4, 0.6}}}};
    scene.quads = {{0, {0, 0, 0}}};
    const fs::path file = writeQuadScene(dir, scene);
    const auto byte = [](double v) { return std::round(v * 255.0) / 255.0; };
    const std::pair<const char*, glm::dvec3> cases[] = {
        {"metallic", glm::dvec3(byte(0.75) * 0.8)},
        {"roughness", glm::dvec3(byte(0.25) * 0.5)},
        {"occlusion", glm::dvec3(byte(0.5))},
        {"emissive", {0.2, 0.4, 0.6}},
        {"normal", {0.5, 0.5, 1.0}},
        {"uv0", {0.5, 0.5, 0.0}},
    };
    for (const auto& [name, expected] : cases) {
        const auto result = view(file, {"--debug-view", name});
        ASSERT_EQ(result.run.exitCode, 0) << result.run.output;
        const glm::vec3 c = centre(result.image);
        for (int i = 0; i < 3; ++i)
            EXPECT_NEAR(c[i], expected[i], 2e-3) << name << ", channel " << i;
    }
}

// Materials of one shape that differ in their values and names are distinct techniques, drawn with one shader
// variant: what a variant compiles is code, and the values are uniforms.
TEST(TexviewCore, TechniquesDifferingOnlyInValuesShareAShaderVariant) {
    const auto dir = freshOutputDirectory("texview-shared-variant");
    QuadScene scene;
    scene.materials = {
        {{"name", "red"},
         {"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0, 1}}, {"roughnessFactor", 0.3}}}},
        {{"name", "blue"},
         {"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 1, 1}}, {"roughnessFactor", 0.8}}}}};
    scene.quads = {{0, {-1.2f, 0, 0}}, {1, {1.2f, 0, 0}}};
    const auto result = view(writeQuadScene(dir, scene), {});
    ASSERT_EQ(result.run.exitCode, 0) << result.run.output;
    EXPECT_NE(result.run.output.find("(2 techniques, 1 shader variants, "), std::string::npos)
        << result.run.output;
}

// --form auto measures both forms of each technique and keeps the faster one among those within the accuracy
// asked (1/255): the picture is the fused form's within that, and --explain says what was measured.
TEST(TexviewCore, AutoFormMeasuresEachTechnique) {
    const auto dir = freshOutputDirectory("texview-auto");
    writeSolidImage(dir / "base.png", {0.9f, 0.5f, 0.2f, 1.0f});
    QuadScene scene;
    scene.images = {{{"uri", "base.png"}}};
    scene.textures = {{{"source", 0}}};
    scene.materials = {
        {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"roughnessFactor", 0.6}}},
         {"emissiveFactor", {0.1, 0.0, 0.0}}}};
    scene.quads = {{0, {0, 0, 0}}};
    const fs::path file = writeQuadScene(dir, scene);
    const auto fused = view(file, {});
    const auto automatic = view(file, {"--form", "auto", "--explain"});
    ASSERT_EQ(automatic.run.exitCode, 0) << automatic.run.output;
    EXPECT_NE(automatic.run.output.find("note: AUTO chose "), std::string::npos) << automatic.run.output;
    EXPECT_NE(automatic.run.output.find(" ms multi-pass"), std::string::npos) << automatic.run.output;
    ASSERT_FALSE(fused.image.empty());
    const ImageStats apart = compareImages(automatic.image, fused.image, {});
    EXPECT_FALSE(apart.sizeMismatch);
    EXPECT_LE(apart.max * 255.0, 1.0 + 1e-3) << apart.describe();
}

// A camera 3 units in front of the quad with a vertical field of view of 2 atan(1/3) sees exactly the quad
// from top to bottom: on a square image every pixel is the quad's. So does an orthographic one of
// magnification 1, from any distance.
TEST(TexviewCore, TheFilesCameraIsUsed) {
    const auto dir = freshOutputDirectory("texview-camera");
    QuadScene scene;
    scene.materials = {{{"pbrMetallicRoughness", {{"baseColorFactor", {0.0, 1.0, 0.0, 1.0}}}}}};
    scene.quads = {{0, {0, 0, 0}}};
    scene.extra = {
        {"cameras",
         {{{"type", "perspective"},
           {"perspective", {{"yfov", 2.0 * std::atan(1.0 / 3.0)}, {"znear", 0.1}, {"aspectRatio", 1.0}}}},
          {{"type", "orthographic"},
           {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 0.1}, {"zfar", 10.0}}}}}}};
    scene.extraNodes = {{{"camera", 0}, {"translation", {0, 0, 3}}},
                        {{"camera", 1}, {"translation", {0, 0, 5}}}};
    const auto file = writeQuadScene(dir, scene);
    const auto result = view(file, {"--camera", "0", "--debug-view", "base-color"});
    ASSERT_EQ(result.run.exitCode, 0) << result.run.output;
    int quadPixels = 0;
    for (int y = 0; y < result.image.height; ++y)
        for (int x = 0; x < result.image.width; ++x)
            quadPixels += result.image.at(x, y, 1) > 0.99f && result.image.at(x, y, 0) < 0.01f;
    EXPECT_EQ(quadPixels, result.image.width * result.image.height);
    // The orthographic camera: xmag = ymag = 1 shows exactly the 2 x 2 quad.
    const auto orthographic = view(file, {"--camera", "1", "--debug-view", "base-color"});
    ASSERT_EQ(orthographic.run.exitCode, 0) << orthographic.run.output;
    int orthographicPixels = 0;
    for (int y = 0; y < orthographic.image.height; ++y)
        for (int x = 0; x < orthographic.image.width; ++x)
            orthographicPixels +=
                orthographic.image.at(x, y, 1) > 0.99f && orthographic.image.at(x, y, 0) < 0.01f;
    EXPECT_EQ(orthographicPixels, orthographic.image.width * orthographic.image.height);
    const auto missing = view(file, {"--camera", "2"});
    EXPECT_EQ(missing.run.exitCode, 1);
    EXPECT_NE(missing.run.output.find("has 2 cameras; --camera 2 does not exist"), std::string::npos)
        << missing.run.output;
}

// Classic shading on a rough dielectric facing the camera: Blinn-Phong's diffuse term, (ambient 0.25 + n.l)
// times the base colour, with no highlight (gloss 1 - roughness = 0), times the occlusion map as a light map.
// The light is (0.3, 0.8, 0.5) normalized, so n.l = 0.5 / 0.98995.
TEST(TexviewCore, ClassicShadingIsBlinnPhongWithOcclusionAsALightMap) {
    const auto dir = freshOutputDirectory("texview-classic");
    writeSolidImage(dir / "occlusion.png", {0.5f, 0.5f, 0.5f, 1.0f});
    QuadScene scene;
    scene.images = {{{"uri", "occlusion.png"}}};
    scene.textures = {{{"source", 0}}};
    scene.materials = {
        {{"pbrMetallicRoughness",
          {{"baseColorFactor", {0.8, 0.4, 0.2, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}},
         {"occlusionTexture", {{"index", 0}}}}};
    scene.quads = {{0, {0, 0, 0}}};
    const auto result = view(writeQuadScene(dir, scene), {"--shading", "classic"});
    ASSERT_EQ(result.run.exitCode, 0) << result.run.output;
    const double light = 0.25 + 0.5 / std::sqrt(0.3 * 0.3 + 0.8 * 0.8 + 0.5 * 0.5);
    const double occlusion = 128.0 / 255.0; // the PNG's byte, read as linear data
    const glm::vec3 c = centre(result.image);
    const glm::dvec3 base(0.8, 0.4, 0.2);
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(c[i], base[i] * light * occlusion, 2e-4) << "channel " << i;
}

TEST(TexviewCore, RequiredExtensionsItLacksAreRefusedOptionalOnesWarned) {
    const auto dir = freshOutputDirectory("texview-extensions");
    QuadScene scene;
    scene.materials = {json::object()};
    scene.quads = {{0, {0, 0, 0}}};
    scene.extra = {{"extensionsUsed", {"KHR_texture_basisu", "EXT_unknown_thing"}},
                   {"extensionsRequired", {"KHR_texture_basisu"}}};
    const auto refused = view(writeQuadScene(dir / "required", scene), {});
    EXPECT_EQ(refused.run.exitCode, 1);
    EXPECT_NE(refused.run.output.find("extensionsRequired: texgraph does not implement KHR_texture_basisu"),
              std::string::npos)
        << refused.run.output;
    EXPECT_FALSE(fs::exists(dir / "required" / "view.exr"));

    scene.extra = {{"extensionsUsed", {"EXT_unknown_thing"}}};
    const auto warned = view(writeQuadScene(dir / "optional", scene), {});
    EXPECT_EQ(warned.run.exitCode, 0) << warned.run.output;
    EXPECT_NE(warned.run.output.find("warning: " + (dir / "optional" / "scene.gltf").string() +
                                     ": extensionsUsed: EXT_unknown_thing is not implemented and is ignored"),
              std::string::npos)
        << warned.run.output;
}

// A material's defects are named by their JSON path, with the file, and nothing is written.
TEST(TexviewCore, MaterialErrorsNameTheFileAndTheJsonPath) {
    const auto dir = freshOutputDirectory("texview-material-errors");
    const std::pair<nlohmann::json, std::string> cases[] = {
        {{{"pbrMetallicRoughness", {{"metallicFactor", 1.5}}}},
         "materials[0].pbrMetallicRoughness.metallicFactor: 1.5 is outside [0, 1]"},
        {{{"normalTexture", {{"index", 9}}}}, "materials[0].normalTexture.index: texture 9 does not exist"},
        {{{"alphaMode", "SHINY"}}, "materials[0].alphaMode: unknown mode \"SHINY\""},
        {{{"emissiveTexture",
           {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"scale", {1, "x"}}}}}}}}},
         "materials[0].emissiveTexture.extensions.KHR_texture_transform.scale[1]: expected a number"},
    };
    int index = 0;
    for (const auto& [material, expected] : cases) {
        QuadScene scene;
        writeSolidImage(dir / std::to_string(index) / "base.png", {1, 1, 1, 1});
        scene.images = {{{"uri", "base.png"}}};
        scene.textures = {{{"source", 0}}};
        scene.materials = {material};
        scene.quads = {{0, {0, 0, 0}}};
        const auto file = writeQuadScene(dir / std::to_string(index++), scene);
        const auto result = view(file, {});
        EXPECT_EQ(result.run.exitCode, 1) << result.run.output;
        EXPECT_NE(result.run.output.find(file.string() + ": " + expected), std::string::npos)
            << expected << "\n"
            << result.run.output;
        EXPECT_FALSE(std::filesystem::exists(file.parent_path() / "view.exr"));
    }
}

TEST(TexviewCore, UsageErrorsExitTwo) {
    const auto dir = freshOutputDirectory("texview-usage");
    QuadScene scene;
    scene.materials = {json::object()};
    scene.quads = {{0, {0, 0, 0}}};
    const auto file = writeQuadScene(dir, scene).string();
    for (const std::vector<std::string>& arguments : {std::vector<std::string>{file, "--size", "0x10"},
                                                      {file, "--orbit", "1,2"},
                                                      {file, "--debug-view", "sparkles"},
                                                      {file, "--shading", "toon"},
                                                      {file, "--out", (dir / "x.jpg").string()},
                                                      {file, "--camera", "0", "--orbit", "0,0,0"},
                                                      {}}) {
        const auto result = runProgram("texgraph-view", arguments);
        EXPECT_EQ(result.exitCode, 2) << result.output;
    }
    EXPECT_FALSE(fs::exists(dir / "x.jpg"));
}

} // namespace
} // namespace texgraph::testing
