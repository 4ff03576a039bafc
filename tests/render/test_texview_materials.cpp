// glTF material extensions against closed forms, on quads the tests write. KHR_materials_ior: a black
// dielectric mirror seen straight on under a uniform sky L reflects L x F0 (the split sum's scale is 1 and
// its bias 0 there), F0 = ((ior - 1) / (ior + 1))^2: 0.04 at glTF's default 1.5 (the same picture as a file
// without the extension), 1/9 at 2, none at 1; an ior outside [1, 10] is refused naming its JSON path.
#include "quad_scene.hpp"
#include "run_program.hpp"
#include "texgraph/image_io.hpp"
#include "texview_run.hpp"

#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A black dielectric mirror, with KHR_materials_ior's `ior` where one is given.
fs::path mirrorQuad(const fs::path& dir, std::optional<double> ior) {
    QuadScene scene;
    json material = {
        {"pbrMetallicRoughness",
         {{"baseColorFactor", {0, 0, 0, 1}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.0}}}};
    if (ior) {
        material["extensions"] = {{"KHR_materials_ior", {{"ior", *ior}}}};
        scene.extra = {{"extensionsUsed", {"KHR_materials_ior"}}};
    }
    scene.materials = {material};
    scene.quads = {{0, {0, 0, 0}}};
    return writeQuadScene(dir, scene);
}

TEST(TexviewMaterials, IorSetsTheDielectricsF0) {
    const fs::path dir = freshOutputDirectory("texview-materials-ior");
    const fs::path sky = writeUniformSky(dir, 0.5f);
    const auto centre = [&](std::optional<double> ior, const std::string& name) {
        const fs::path scene = mirrorQuad(dir / name, ior);
        const Image image = texviewImage(scene, dir / name / "view.exr",
                                         {"--size", "32x32", "--env", sky.string(), "--env-size", "32",
                                          "--tonemap", "none", "--background", "0,0,0"});
        return image.empty() ? -1.0 : static_cast<double>(image.at(16, 16, 1));
    };
    const double none = centre(std::nullopt, "none"), standard = centre(1.5, "standard");
    const double dense = centre(2.0, "dense"), vacuum = centre(1.0, "vacuum");
    std::cout << "mirror under 0.5: no extension " << none << ", ior 1.5 " << standard << ", ior 2 " << dense
              << ", ior 1 " << vacuum << "\n";
    EXPECT_NEAR(none, 0.5 * 0.04, 0.5 * 0.04 * 0.08) << "glTF's default F0 of 0.04";
    EXPECT_NEAR(standard, none, 1e-6) << "ior 1.5 is the default";
    EXPECT_NEAR(dense / none, (1.0 / 9.0) / 0.04, 0.05 * (1.0 / 9.0) / 0.04) << "F0 = 1/9 at ior 2";
    EXPECT_LT(vacuum, 0.002) << "no reflection at ior 1";

    const fs::path bad = mirrorQuad(dir / "bad", 0.5);
    const auto run = runProgram("texgraph-view", {bad.string(), "--out", (dir / "bad.png").string()});
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("materials[0].extensions.KHR_materials_ior.ior"), std::string::npos)
        << run.output;
    EXPECT_FALSE(fs::exists(dir / "bad.png"));
}

} // namespace
} // namespace texgraph::testing
