// KHR_materials_specular, _transmission, _volume, _clearcoat and _sheen on quads the tests write, each
// against its closed form at the quad's centre, seen straight on (n.v = 1, where the split sum of a mirror
// has scale 1 and bias 0):
//   specular      a black dielectric mirror under a uniform sky L reflects L x w x min(F0 x colour, 1);
//   transmission  under a sky black in front of the quad and green (G) behind it, a white mirror passes on
//                 (1 - F0) G x the transmission (the irradiance in front is exactly zero for a hemisphere:
//                 its band-limited projection has no band-2 terms and bands 0 and 1 cancel at the pole);
//                 a volume's absorption takes attenuationColor^(thickness / distance) of it;
//   clearcoat     over a black mirror in a uniform sky: L F0 (1 - c F_c) + c L (F0 A.x + A.y) at the coat's
//                 roughness (F_c = F0 straight on);
//   sheen         over a black mirror: L F0 (1 - 0.157 max(colour)) + pi L x colour x three.js's fit.
// Each texture case reads a uniform texture of known value, so that the product of texture and factor is
// checked, not only the factor.
#include "quad_scene.hpp"
#include "run_program.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/image_lighting.hpp"
#include "texview_run.hpp"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kPi = glm::pi<double>();
constexpr float kSky = 0.5f;

// One quad of `material` (its extensions listed as used), with a 4x4 texture of `texel` (sRGB bytes as
// stored) as texture 0 where one is given.
fs::path layeredQuad(const fs::path& dir, json material, std::optional<glm::vec4> texel = std::nullopt) {
    QuadScene scene;
    if (texel) {
        writeSolidImage(dir / "texel.png", *texel, 4);
        scene.images = {{{"uri", "texel.png"}}};
        scene.textures = {{{"source", 0}}};
    }
    json used = json::array();
    if (material.contains("extensions"))
        for (const auto& [name, value] : material["extensions"].items())
            used.push_back(name);
    scene.extra = {{"extensionsUsed", used}};
    scene.materials = {std::move(material)};
    scene.quads = {{0, {0, 0, 0}}};
    return writeQuadScene(dir, scene);
}

json mirror(glm::vec3 base, json extensions) {
    return {{"pbrMetallicRoughness",
             {{"baseColorFactor", {base.r, base.g, base.b, 1}},
              {"metallicFactor", 0.0},
              {"roughnessFactor", 0.0}}},
            {"extensions", std::move(extensions)}};
}

// The linear colour at the centre of the quad as texgraph-view draws it (no tone curve, black background).
glm::dvec3 centre(const fs::path& scene, const fs::path& sky) {
    const Image image = texviewImage(scene, scene.parent_path() / "view.exr",
                                     {"--size", "32x32", "--env", sky.string(), "--env-size", "32",
                                      "--tonemap", "none", "--background", "0,0,0"});
    if (image.empty()) return glm::dvec3(-1.0);
    return {image.at(16, 16, 0), image.at(16, 16, 1), image.at(16, 16, 2)};
}

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance,
                const std::string& what) {
    std::cout << what << ": " << actual.r << " " << actual.g << " " << actual.b << " (expected " << expected.r
              << " " << expected.g << " " << expected.b << ")\n";
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(actual[c], expected[c], tolerance) << what << ", channel " << c;
}

TEST(TexviewMaterialLayers, SpecularWeightsAndColoursTheDielectricsFresnel) {
    const fs::path dir = freshOutputDirectory("texview-layers-specular");
    const fs::path sky = writeUniformSky(dir, kSky);
    const auto specular = [&](const std::string& name, json extension, std::optional<glm::vec4> texel = {}) {
        return centre(
            layeredQuad(dir / name, mirror(glm::vec3(0.0f), {{"KHR_materials_specular", extension}}), texel),
            sky);
    };
    const double f0 = 0.04 * kSky, tolerance = 0.08 * f0;
    expectNear(specular("none", json::object()), glm::dvec3(f0), tolerance, "defaults (weight 1, colour 1)");
    expectNear(specular("weight0", {{"specularFactor", 0.0}}), glm::dvec3(0.0), 1e-4, "specularFactor 0");
    expectNear(specular("weight-half", {{"specularFactor", 0.5}}), glm::dvec3(0.5 * f0), tolerance,
               "specularFactor 0.5");
    expectNear(specular("colour", {{"specularColorFactor", {2.0, 1.0, 0.0}}}), glm::dvec3(2 * f0, f0, 0),
               2 * tolerance, "specularColorFactor (2, 1, 0)");
    expectNear(specular("hdr", {{"specularColorFactor", {25.0, 25.0, 25.0}}}), glm::dvec3(kSky), 0.08 * kSky,
               "specularColorFactor 25: F0 = min(0.04 x 25, 1) = 1, a perfect mirror");
    // The texture's alpha 0.5 (stored as 128/255) weights the Fresnel; its sRGB colour 0.5 is 0.2140 linear.
    const double half = 128.0 / 255.0, linear = srgbToLinear(128.0f / 255.0f);
    expectNear(specular("weight-texture", {{"specularTexture", {{"index", 0}}}}, glm::vec4(1, 1, 1, 0.5f)),
               glm::dvec3(half * f0), tolerance, "specularTexture alpha 0.5");
    expectNear(specular("colour-texture",
                        {{"specularColorTexture", {{"index", 0}}}, {"specularColorFactor", {25, 25, 25}}},
                        glm::vec4(0.5f, 0.5f, 0.5f, 1)),
               glm::dvec3(linear * kSky), 0.08 * linear * kSky, "specularColorTexture 0.5 x 25");
}

// Black in front of the quad (+z, where the camera is), green behind it.
fs::path behindSky(const fs::path& dir) {
    return writeSky(dir / "behind.exr", 64, 32, [](int x, int) {
        // Columns: azimuth about +y from -z through +x; the middle half is the -z hemisphere.
        const bool behind = x >= 16 && x < 48;
        return behind ? glm::vec4(0.0f, kSky, 0.0f, 1.0f) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    });
}

TEST(TexviewMaterialLayers, TransmissionPassesOnWhatIsBehindTheSurface) {
    const fs::path dir = freshOutputDirectory("texview-layers-transmission");
    const fs::path sky = behindSky(dir);
    const auto through = [&](const std::string& name, glm::vec3 base, json extensions,
                             std::optional<glm::vec4> texel = {}) {
        return centre(layeredQuad(dir / name, mirror(base, std::move(extensions)), texel), sky);
    };
    const double passed = (1.0 - 0.04) * kSky;
    const double tolerance = 0.04 * passed;
    expectNear(through("opaque", glm::vec3(1.0f), json::object()), glm::dvec3(0.0), 0.01 * kSky,
               "no transmission: the front is black");
    const json full = {{"KHR_materials_transmission", {{"transmissionFactor", 1.0}}}};
    expectNear(through("full", glm::vec3(1.0f), full), glm::dvec3(0, passed, 0), tolerance, "transmission 1");
    expectNear(
        through("half", glm::vec3(1.0f), {{"KHR_materials_transmission", {{"transmissionFactor", 0.5}}}}),
        glm::dvec3(0, 0.5 * passed, 0), tolerance, "transmission 0.5");
    expectNear(through("red", glm::vec3(1.0f, 0.0f, 0.0f), full), glm::dvec3(0.0), 0.01 * kSky,
               "a red surface passes no green on");
    const double texel = 128.0 / 255.0; // the texture's red, linear data
    expectNear(through("texture", glm::vec3(1.0f),
                       {{"KHR_materials_transmission",
                         {{"transmissionFactor", 1.0}, {"transmissionTexture", {{"index", 0}}}}}},
                       glm::vec4(0.5f, 0.5f, 0.5f, 1)),
               glm::dvec3(0, texel * passed, 0), tolerance, "transmissionTexture 0.5");
    // KHR_materials_volume: green attenuated to 0.25 over 1 unit, through 2 units: 0.25^2.
    json volume = full;
    volume["KHR_materials_volume"] = {
        {"thicknessFactor", 2.0}, {"attenuationDistance", 1.0}, {"attenuationColor", {1.0, 0.25, 1.0}}};
    expectNear(through("volume", glm::vec3(1.0f), volume), glm::dvec3(0, 0.0625 * passed, 0), tolerance,
               "attenuationColor 0.25 over 2 distances");
}

TEST(TexviewMaterialLayers, ClearcoatReflectsOverTheBaseAndTakesFromIt) {
    const fs::path dir = freshOutputDirectory("texview-layers-clearcoat");
    const fs::path sky = writeUniformSky(dir, kSky);
    const auto coated = [&](const std::string& name, json extension, std::optional<glm::vec4> texel = {}) {
        return centre(
            layeredQuad(dir / name, mirror(glm::vec3(0.0f), {{"KHR_materials_clearcoat", extension}}), texel),
            sky);
    };
    const double base = 0.04 * kSky;
    const auto expected = [&](double strength, double roughness) {
        const glm::dvec2 albedo = directionalAlbedo(1.0, clearcoatRoughness(roughness), 4096);
        return base * (1.0 - strength * 0.04) + strength * kSky * (0.04 * albedo.x + albedo.y);
    };
    expectNear(coated("none", {{"clearcoatFactor", 0.0}}), glm::dvec3(base), 0.08 * base,
               "clearcoatFactor 0");
    const double full = expected(1.0, 0.0);
    expectNear(coated("full", {{"clearcoatFactor", 1.0}}), glm::dvec3(full), 0.08 * full, "a mirror coat");
    const double half = expected(0.5, 0.0);
    expectNear(coated("texture", {{"clearcoatFactor", 1.0}, {"clearcoatTexture", {{"index", 0}}}},
                      glm::vec4(0.5f, 0.0f, 0.0f, 1)),
               glm::dvec3(expected(128.0 / 255.0, 0.0)), 0.08 * half, "clearcoatTexture red 0.5");
    // A normal map of the coat's own, every texel tilting the coat's normal by 60 degrees along the tangent
    // (stored as 8-bit data, (sin 60, 0, cos 60) / 2 + 1/2): the coat is seen at n.v = 1/2, where its Fresnel
    // is 0.04 + 0.96 / 32 and its split sum is looked up; the base below stays unbumped.
    {
        const glm::vec4 texel(238.0f / 255, 128.0f / 255, 191.0f / 255, 1.0f);
        const glm::dvec3 c = glm::dvec3(texel) * 2.0 - 1.0;
        const double nDotV = c.z / glm::length(c);
        const glm::dvec2 albedo = directionalAlbedo(nDotV, clearcoatRoughness(0.0), 4096);
        const double fresnel = 0.04 + 0.96 * std::pow(1.0 - nDotV, 5.0);
        const double tilted = base * (1.0 - fresnel) + kSky * (0.04 * albedo.x + albedo.y);
        expectNear(coated("normal-map",
                          {{"clearcoatFactor", 1.0}, {"clearcoatNormalTexture", {{"index", 0}}}}, texel),
                   glm::dvec3(tilted), 0.05 * tilted,
                   "clearcoatNormalTexture tilting the coat by 60 degrees");
        EXPECT_GT(tilted, 1.1 * full) << "the tilt is seen: the coat reflects more at n.v = 1/2";
    }
    const double rough = expected(1.0, 1.0);
    expectNear(coated("rough",
                      {{"clearcoatFactor", 1.0},
                       {"clearcoatRoughnessFactor", 1.0},
                       {"clearcoatRoughnessTexture", {{"index", 0}}}},
                      glm::vec4(0.0f, 1.0f, 0.0f, 1)),
               glm::dvec3(rough), 0.08 * rough, "clearcoatRoughnessTexture green 1");
}

TEST(TexviewMaterialLayers, SheenAddsThreeJsSheenOverTheBase) {
    const fs::path dir = freshOutputDirectory("texview-layers-sheen");
    const fs::path sky = writeUniformSky(dir, kSky);
    const auto sheen = [&](const std::string& name, json extension, std::optional<glm::vec4> texel = {}) {
        return centre(
            layeredQuad(dir / name, mirror(glm::vec3(0.0f), {{"KHR_materials_sheen", extension}}), texel),
            sky);
    };
    const double base = 0.04 * kSky;
    // Straight on at roughness 0.5, three.js's fit is (e^-5.3425 + 0.025) / pi (test_material_layer_brdfs).
    const double fit = (std::exp(-5.3425) + 0.025) / kPi;
    const glm::dvec3 color(1.0, 0.5, 0.0);
    const glm::dvec3 expected = base * (1.0 - 0.157) + kPi * kSky * color * fit;
    expectNear(sheen("factor", {{"sheenColorFactor", {1.0, 0.5, 0.0}}, {"sheenRoughnessFactor", 0.5}}),
               expected, 0.06 * expected.r, "sheen (1, 0.5, 0) at roughness 0.5");
    expectNear(sheen("black", {{"sheenColorFactor", {0.0, 0.0, 0.0}}, {"sheenRoughnessFactor", 0.5}}),
               glm::dvec3(base), 0.08 * base, "a black sheen is no sheen");
    // Colour from the texture (sRGB white), roughness 0.5 from its alpha (128/255) x factor 1.
    const double roughness = 128.0 / 255.0;
    const double texturedFit = sheenEnvironmentBrdf(1.0, roughness);
    const glm::dvec3 textured = base * (1.0 - 0.157) + kPi * kSky * glm::dvec3(1.0) * texturedFit;
    expectNear(sheen("texture",
                     {{"sheenColorFactor", {1.0, 1.0, 1.0}},
                      {"sheenRoughnessFactor", 1.0},
                      {"sheenColorTexture", {{"index", 0}}},
                      {"sheenRoughnessTexture", {{"index", 0}}}},
                     glm::vec4(1.0f, 1.0f, 1.0f, 0.5f)),
               textured, 0.06 * textured.r, "sheen textures");
}

// --explain names each extension's use, the layers of each variant and the materials' factors; a coat of
// strength 0 changes nothing, so it is not drawn and its texture is never decoded; classic shading says it
// leaves the layers out.
TEST(TexviewMaterialLayers, ExplainNamesTheLayersAndLeavesOutWhatChangesNothing) {
    const fs::path dir = freshOutputDirectory("texview-layers-explain");
    writeSolidImage(dir / "coat.png", {1, 1, 1, 1}, 4);
    QuadScene scene;
    scene.images = {{{"uri", "coat.png"}}};
    scene.textures = {{{"source", 0}}};
    scene.materials = {
        {{"name", "uncoated"},
         {"extensions",
          {{"KHR_materials_clearcoat", {{"clearcoatFactor", 0.0}, {"clearcoatTexture", {{"index", 0}}}}}}}},
        {{"name", "velvet"},
         {"extensions",
          {{"KHR_materials_sheen", {{"sheenColorFactor", {1.0, 0.5, 0.0}}, {"sheenRoughnessFactor", 0.5}}},
           {"KHR_materials_clearcoat", {{"clearcoatFactor", 1.0}}}}}}};
    scene.quads = {{0, {-1.5f, 0, 0}}, {1, {1.5f, 0, 0}}};
    scene.extra = {{"extensionsUsed", {"KHR_materials_clearcoat", "KHR_materials_sheen"}}};
    const fs::path file = writeQuadScene(dir, scene);
    const auto explain = [&](std::vector<std::string> extra) {
        std::vector<std::string> arguments{file.string(), "--out", (dir / "view.png").string(),
                                           "--size",      "64x32", "--explain"};
        arguments.insert(arguments.end(), extra.begin(), extra.end());
        const auto run = runProgram("texgraph-view", arguments);
        EXPECT_EQ(run.exitCode, 0) << run.output;
        return run.output;
    };
    const std::string text = explain({});
    for (const char* expected :
         {"extension KHR_materials_clearcoat: a clear coat (F0 0.04) over the material: a CLEARCOAT stage",
          "extension KHR_materials_sheen: a sheen over the base",
          "pbr untextured+KHR_materials_sheen+KHR_materials_clearcoat",
          "\"velvet\": baseColorFactor (1, 1, 1, 1)",
          ", sheen (1, 0.5, 0) roughness 0.5, clearcoat 1 roughness 0",
          "\"uncoated\": baseColorFactor (1, 1, 1, 1)", "0 images of 1 decoded"})
        EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
    EXPECT_EQ(text.find("not implemented"), std::string::npos) << text;
    const std::string classic = explain({"--shading", "classic"});
    EXPECT_NE(
        classic.find("KHR_materials_clearcoat, _sheen, _transmission and _specular are drawn by the pbr "
                     "shading only"),
        std::string::npos)
        << classic;
}

// Out-of-range factors are refused naming their JSON path, with no output.
TEST(TexviewMaterialLayers, BadFactorsNameTheirPath) {
    const fs::path dir = freshOutputDirectory("texview-layers-bad");
    for (const auto& [extension, member, value] :
         {std::tuple{"KHR_materials_clearcoat", "clearcoatFactor", json(2.0)},
          std::tuple{"KHR_materials_sheen", "sheenColorFactor", json({1.0, 2.0, 0.0})},
          std::tuple{"KHR_materials_transmission", "transmissionFactor", json(-0.5)},
          std::tuple{"KHR_materials_specular", "specularFactor", json("high")}}) {
        const fs::path scene =
            layeredQuad(dir / extension, mirror(glm::vec3(0.0f), {{extension, {{member, value}}}}));
        const auto run = runProgram("texgraph-view", {scene.string(), "--out", (dir / "bad.png").string()});
        EXPECT_EQ(run.exitCode, 1) << run.output;
        const std::string path = std::string("materials[0].extensions.") + extension + "." + member;
        EXPECT_NE(run.output.find(path), std::string::npos) << run.output;
        EXPECT_FALSE(fs::exists(dir / "bad.png"));
    }
}

} // namespace
} // namespace texgraph::testing
