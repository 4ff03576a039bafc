// Animations, skins, morph targets and KHR_mesh_quantization as texgraph-view reads and poses them, checked
// against the closed forms of glTF 2.0's appendix C (linear, step, cubic Hermite, slerp), of skinning
// (sum of weight x world(joint) x inverseBind) and of morphing (rest + sum of weight x displacement), on
// files the tests write; on the shared models, the quantized AnimatedMorphCube against its float twin.
#include "gltf_builder.hpp"
#include "texgraph/error.hpp"
#include "texgraph/view_scene.hpp"

#include <cmath>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::GltfBuilder;
using testing::loadViewSceneError;

constexpr int kFloat = 5126, kByte = 5120, kUByte = 5121, kShort = 5122, kUShort = 5123;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(TEXGRAPH_TEST_OUTPUT_DIR) / "view-animation" / name;
    fs::remove_all(dir);
    return dir;
}

// A triangle list quad (-1..1 in x and y, z 0), its accessors in the builder; returns the primitive's JSON.
json quadPrimitive(GltfBuilder& b) {
    const int position = b.accessor<float>({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, kFloat, "VEC3");
    const int normal = b.accessor<float>({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, kFloat, "VEC3");
    const int indices = b.accessor<std::uint16_t>({0, 1, 2, 0, 2, 3}, kUShort, "SCALAR");
    return {{"attributes", {{"POSITION", position}, {"NORMAL", normal}}}, {"indices", indices}};
}

glm::vec3 translationOf(const glm::mat4& world) {
    return glm::vec3(world[3]);
}

AnimationSampler sampler(std::vector<float> times, std::vector<float> values, int width,
                         Interpolation interpolation) {
    return {.times = std::move(times),
            .values = std::move(values),
            .width = width,
            .interpolation = interpolation};
}

TEST(AnimationSampling, LinearStepAndClampedEnds) {
    const auto linear = sampler({1, 3}, {0, 0, 0, 4, -2, 8}, 3, Interpolation::Linear);
    EXPECT_EQ(sampleAnimation(linear, 0.0, AnimationPath::Translation), (std::vector<float>{0, 0, 0}));
    EXPECT_EQ(sampleAnimation(linear, 2.5, AnimationPath::Translation), (std::vector<float>{3, -1.5f, 6}));
    EXPECT_EQ(sampleAnimation(linear, 9.0, AnimationPath::Translation), (std::vector<float>{4, -2, 8}));
    const auto step = sampler({1, 3}, {0, 0, 0, 4, -2, 8}, 3, Interpolation::Step);
    EXPECT_EQ(sampleAnimation(step, 2.99, AnimationPath::Translation), (std::vector<float>{0, 0, 0}));
    EXPECT_EQ(sampleAnimation(step, 3.0, AnimationPath::Translation), (std::vector<float>{4, -2, 8}));
}

TEST(AnimationSampling, CubicSplineIsTheHermiteOfAppendixC) {
    // Keys (in-tangent, value, out-tangent) of one component: 0 -> 1 over 2 s, out-tangent 3, in-tangent -1.
    const auto cubic = sampler({0, 2}, {0, 0, 3, -1, 1, 0}, 1, Interpolation::CubicSpline);
    for (const double t : {0.0, 0.5, 1.0, 1.5, 2.0}) {
        const double u = t / 2.0, delta = 2.0;
        const double expected = (2 * u * u * u - 3 * u * u + 1) * 0 +
                                (u * u * u - 2 * u * u + u) * delta * 3 + (-2 * u * u * u + 3 * u * u) * 1 +
                                (u * u * u - u * u) * delta * -1;
        EXPECT_NEAR(sampleAnimation(cubic, t, AnimationPath::Scale)[0], expected, 1e-6) << "t = " << t;
    }
}

TEST(AnimationSampling, RotationsSlerpAlongTheShorterArc) {
    const glm::dquat quarter = glm::angleAxis(glm::radians(90.0), glm::dvec3(0, 1, 0));
    // The second key given as -q, the same rotation: the path still turns by 45 degrees at the middle.
    const auto rotation = sampler({0, 1},
                                  {0, 0, 0, 1, static_cast<float>(-quarter.x), static_cast<float>(-quarter.y),
                                   static_cast<float>(-quarter.z), static_cast<float>(-quarter.w)},
                                  4, Interpolation::Linear);
    const auto v = sampleAnimation(rotation, 0.5, AnimationPath::Rotation);
    const glm::dquat q(v[3], v[0], v[1], v[2]);
    EXPECT_NEAR(std::abs(q.w), std::cos(glm::radians(22.5)), 1e-6);
    EXPECT_NEAR(std::abs(q.y), std::sin(glm::radians(22.5)), 1e-6);
    EXPECT_NEAR(glm::length(q), 1.0, 1e-6);
}

// A parent node moved by a translation channel (0 -> (2, 0, 0) over 2 s) with the quad on a child at (0, 1,
// 0).
fs::path translatedQuad(const fs::path& dir) {
    GltfBuilder b;
    json& d = b.document();
    d["meshes"] = {{{"primitives", {quadPrimitive(b)}}}};
    d["nodes"] = {{{"children", {1}}, {"name", "mover"}}, {{"mesh", 0}, {"translation", {0, 1, 0}}}};
    d["scenes"] = {{{"nodes", {0}}}};
    const int times = b.accessor<float>({0, 2}, kFloat, "SCALAR");
    const int values = b.accessor<float>({0, 0, 0, 2, 0, 0}, kFloat, "VEC3");
    d["animations"] = {
        {{"samplers", {{{"input", times}, {"output", values}}}},
         {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}}};
    return b.write(dir);
}

TEST(ViewAnimation, ANodeAnimationMovesItsChildren) {
    ViewScene scene = loadViewScene(translatedQuad(scratch("translation")));
    ASSERT_EQ(scene.animations.size(), 1u);
    EXPECT_FLOAT_EQ(scene.animationEnd(), 2.0f);
    EXPECT_EQ(translationOf(scene.primitives[0].world), glm::vec3(0, 1, 0)); // the rest pose
    poseViewScene(scene, 0.5);
    EXPECT_EQ(translationOf(scene.primitives[0].world), glm::vec3(0.5f, 1, 0));
    EXPECT_FLOAT_EQ(scene.boundsMin.x, -0.5f);
    EXPECT_FLOAT_EQ(scene.boundsMax.x, 1.5f);
    poseViewScene(scene, 0.5, kNoAnimation);
    EXPECT_EQ(translationOf(scene.primitives[0].world), glm::vec3(0, 1, 0));
}

// Two joints: the root at the origin and a child at (0, 1, 0), turned 90 degrees about +z by the animation at
// 1 s. Inverse bind matrices undo the joints' rest placement, so the rest pose is the mesh as stored.
fs::path skinnedTriangle(const fs::path& dir) {
    GltfBuilder b;
    json& d = b.document();
    const int position = b.accessor<float>({0, 0, 0, 1, 1, 0, 0, 1, 0}, kFloat, "VEC3");
    const int normal = b.accessor<float>({0, 0, 1, 0, 0, 1, 0, 0, 1}, kFloat, "VEC3");
    const int joints = b.accessor<std::uint8_t>({0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0}, kUByte, "VEC4");
    const int weights = b.accessor<float>({1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0}, kFloat, "VEC4");
    const glm::mat4 inverseBind1 = glm::inverse(glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)));
    std::vector<float> inverseBind(32, 0.0f);
    for (int i = 0; i < 4; ++i)
        inverseBind[static_cast<std::size_t>(5 * i)] = 1.0f;
    for (int i = 0; i < 16; ++i)
        inverseBind[16 + static_cast<std::size_t>(i)] = (&inverseBind1[0][0])[i];
    const int bind = b.accessor<float>(inverseBind, kFloat, "MAT4");
    json attributes = {
        {"POSITION", position}, {"NORMAL", normal}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}};
    d["meshes"] = json::array({{{"primitives", json::array({{{"attributes", attributes}}})}}});
    d["skins"] = {{{"joints", {1, 2}}, {"inverseBindMatrices", bind}}};
    // The skinned node's own transform is ignored (glTF 2.0, 3.7.3): a translation here must not show.
    d["nodes"] = {{{"mesh", 0}, {"skin", 0}, {"translation", {5, 5, 5}}},
                  {{"children", {2}}},
                  {{"translation", {0, 1, 0}}}};
    d["scenes"] = {{{"nodes", {0, 1}}}};
    const glm::quat turn = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
    const int times = b.accessor<float>({0, 1}, kFloat, "SCALAR");
    const int values = b.accessor<float>({0, 0, 0, 1, turn.x, turn.y, turn.z, turn.w}, kFloat, "VEC4");
    d["animations"] = {{{"samplers", {{{"input", times}, {"output", values}}}},
                        {"channels", {{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}}}}}};
    return b.write(dir);
}

void expectNear(const glm::vec3& got, const glm::vec3& expected, const char* what) {
    EXPECT_NEAR(got.x, expected.x, 1e-6) << what;
    EXPECT_NEAR(got.y, expected.y, 1e-6) << what;
    EXPECT_NEAR(got.z, expected.z, 1e-6) << what;
}

TEST(ViewAnimation, SkinnedVerticesFollowTheirJointsByWeight) {
    ViewScene scene = loadViewScene(skinnedTriangle(scratch("skin")));
    ASSERT_EQ(scene.skins.size(), 1u);
    const ViewPrimitive& p = scene.primitives[0];
    ASSERT_TRUE(p.deformation);
    EXPECT_EQ(p.world, glm::mat4(1.0f));
    expectNear(p.mesh.vertices[1].position, {1, 1, 0}, "rest, joint 1");
    poseViewScene(scene, 1.0);
    // (1, 1, 0) about (0, 1, 0) by 90 degrees about z is (0, 2, 0); half of each joint: (0.5, 1.5, 0).
    expectNear(p.mesh.vertices[0].position, {0, 0, 0}, "joint 0 alone");
    expectNear(p.mesh.vertices[1].position, {0, 2, 0}, "joint 1 alone");
    expectNear(p.mesh.vertices[2].position, {0, 1, 0}, "half and half"); // (0,1,0) is on joint 1's axis
    expectNear(p.mesh.vertices[1].normal, {0, 0, 1}, "a turn about z keeps +z normals");
    poseViewScene(scene, 0.5);
    const float c = std::cos(glm::radians(45.0f)), s = std::sin(glm::radians(45.0f));
    expectNear(p.mesh.vertices[1].position, {c, 1 + s, 0}, "halfway, slerped");
}

// One morph target moving every vertex by (0, 0, 1) and turning the normals towards +x; weights 0.25 at
// rest (the mesh's), animated 0 -> 1 over 1 s.
fs::path morphedQuad(const fs::path& dir, bool animated) {
    GltfBuilder b;
    json& d = b.document();
    json primitive = quadPrimitive(b);
    const int displacement = b.accessor<float>({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, kFloat, "VEC3");
    const int normalDelta = b.accessor<float>({1, 0, -1, 1, 0, -1, 1, 0, -1, 1, 0, -1}, kFloat, "VEC3");
    primitive["targets"] = {{{"POSITION", displacement}, {"NORMAL", normalDelta}}};
    d["meshes"] = {{{"primitives", {primitive}}, {"weights", {0.25}}}};
    d["nodes"] = {{{"mesh", 0}}};
    d["scenes"] = {{{"nodes", {0}}}};
    if (animated) {
        const int times = b.accessor<float>({0, 1}, kFloat, "SCALAR");
        const int values = b.accessor<float>({0, 1}, kFloat, "SCALAR");
        d["animations"] = {
            {{"samplers", {{{"input", times}, {"output", values}}}},
             {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}}};
    }
    return b.write(dir);
}

TEST(ViewAnimation, MorphTargetsAddTheirWeightedDisplacements) {
    ViewScene scene = loadViewScene(morphedQuad(scratch("morph"), true));
    const ViewPrimitive& p = scene.primitives[0];
    EXPECT_FLOAT_EQ(p.mesh.vertices[0].position.z, 0.25f); // the mesh's default weight
    expectNear(p.mesh.vertices[0].normal, glm::normalize(glm::vec3(0.25f, 0, 0.75f)), "rest normal");
    poseViewScene(scene, 0.5);
    EXPECT_FLOAT_EQ(p.mesh.vertices[2].position.z, 0.5f);
    poseViewScene(scene, 1.0);
    expectNear(p.mesh.vertices[3].normal, {1, 0, 0}, "fully morphed normal");
}

// KHR_mesh_quantization: positions as normalized shorts under a node scale, normals as normalized bytes,
// texture coordinates as unnormalized unsigned bytes and
// the same file without the extension declared refused with the reason.
fs::path quantizedQuad(const fs::path& dir, bool declared) {
    GltfBuilder b;
    json& d = b.document();
    const int position = b.accessor<std::int16_t>(
        {-32767, -32767, 0, 32767, -32767, 0, 32767, 32767, 0, -32767, 32767, 0}, kShort, "VEC3", true);
    const int normal3 =
        b.accessor<std::int8_t>({0, 0, 127, 0, 0, 127, 0, 0, 127, 0, -127, 127}, kByte, "VEC3", true);
    const int uv = b.accessor<std::uint8_t>({0, 2, 2, 2, 2, 0, 0, 0}, kUByte, "VEC2");
    const int indices = b.accessor<std::uint16_t>({0, 1, 2, 0, 2, 3}, kUShort, "SCALAR");
    json attributes = {{"POSITION", position}, {"NORMAL", normal3}, {"TEXCOORD_0", uv}};
    d["meshes"] =
        json::array({{{"primitives", json::array({{{"attributes", attributes}, {"indices", indices}}})}}});
    d["nodes"] = {{{"mesh", 0}, {"scale", {3, 3, 3}}}};
    d["scenes"] = {{{"nodes", {0}}}};
    if (declared) {
        d["extensionsUsed"] = {"KHR_mesh_quantization"};
        d["extensionsRequired"] = {"KHR_mesh_quantization"};
    }
    return b.write(dir);
}

TEST(MeshQuantization, NormalizedAndIntegerAttributesDecodeAsTheExtensionSays) {
    const ViewScene scene = loadViewScene(quantizedQuad(scratch("quantized"), true));
    const auto& v = scene.primitives[0].mesh.vertices;
    EXPECT_EQ(v[2].position, glm::vec3(1, 1, 0));
    EXPECT_FLOAT_EQ(scene.boundsMax.x, 3.0f); // the node's scale dequantizes
    EXPECT_EQ(v[0].uv0, glm::vec2(0, 2));     // integers, not normalized
    expectNear(v[3].normal, glm::normalize(glm::vec3(0, -1, 1)), "renormalized");
}

TEST(MeshQuantization, WithoutTheExtensionQuantizedAttributesAreRefused) {
    try {
        loadViewScene(quantizedQuad(scratch("undeclared"), false));
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("allowed only with KHR_mesh_quantization"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("POSITION"), std::string::npos) << e.what();
    }
}

// A quad on node 0 and one animation of one channel on it, written to `dir`: the sampler's keys and values
// as given (the tests make them wrong in one way each).
fs::path animatedQuad(const fs::path& dir, const std::vector<float>& times, const std::vector<float>& values,
                      const char* type, const char* path, const char* interpolation = "LINEAR") {
    GltfBuilder b;
    json& d = b.document();
    d["meshes"] = {{{"primitives", {quadPrimitive(b)}}}};
    d["nodes"] = {{{"mesh", 0}}};
    d["scenes"] = {{{"nodes", {0}}}};
    const int input = b.accessor<float>(times, kFloat, "SCALAR");
    const int output = b.accessor<float>(values, kFloat, type);
    d["animations"] = {
        {{"samplers", {{{"input", input}, {"output", output}, {"interpolation", interpolation}}}},
         {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", path}}}}}}}};
    return b.write(dir);
}

TEST(ViewAnimation, BadAnimationsAreRefusedNamingTheirPath) {
    const std::string decreasing = loadViewSceneError(
        animatedQuad(scratch("decreasing"), {0, 2, 1}, {0, 0, 0, 1, 1, 1, 2, 2, 2}, "VEC3", "scale"));
    EXPECT_NE(decreasing.find("animations[0].samplers[0].input: key times must increase (element 2"),
              std::string::npos)
        << decreasing;
    const std::string shortOutput = loadViewSceneError(animatedQuad(
        scratch("short-output"), {0, 1}, {0, 0, 0, 1, 1, 1}, "VEC3", "translation", "CUBICSPLINE"));
    EXPECT_NE(shortOutput.find("animations[0].samplers[0].output: 6 values, but 2 keys of 3 (cubic spline: "
                               "in-tangent, value, out-tangent) need 18"),
              std::string::npos)
        << shortOutput;
    const std::string noTargets = loadViewSceneError(
        animatedQuad(scratch("weights-without-targets"), {0, 1}, {0, 1}, "SCALAR", "weights"));
    EXPECT_NE(
        noTargets.find("animations[0].channels[0].target: animates the weights of node 0, whose mesh has no "
                       "morph targets"),
        std::string::npos)
        << noTargets;
    {
        const fs::path dir = scratch("joint-beyond-skin");
        fs::path file = skinnedTriangle(dir);
        std::ifstream in(file);
        json d = json::parse(in);
        d["skins"][0]["joints"] = {1};
        d["skins"][0].erase("inverseBindMatrices");
        std::ofstream(file) << d.dump();
        EXPECT_NE(loadViewSceneError(file).find("JOINTS_0: element 1 names joint 1, but the skin has 1"),
                  std::string::npos)
            << loadViewSceneError(file);
    }
}

TEST(MeshQuantization, SharedQuantizedMorphCubeMatchesItsFloatTwin) {
    const fs::path models = fs::path(TEXGRAPH_SHARED_DIR) / "assets" / "models" / "AnimatedMorphCube";
    if (!fs::exists(models))
        GTEST_SKIP() << "needs ../shared/assets/models/AnimatedMorphCube (not in a user's clone)";
    ViewScene exact = loadViewScene(models / "glTF" / "AnimatedMorphCube.gltf");
    ViewScene quantized = loadViewScene(models / "glTF-Quantized" / "AnimatedMorphCube.gltf");
    ASSERT_EQ(exact.primitives.size(), quantized.primitives.size());
    for (const double t : {0.0, 1.0, 2.5}) {
        poseViewScene(exact, t);
        poseViewScene(quantized, t);
        // The two files order their vertices differently: each posed vertex against the nearest of the
        // other's, both ways.
        const auto worldPositions = [](const ViewPrimitive& p) {
            std::vector<glm::vec3> positions;
            for (const Vertex& v : p.mesh.vertices)
                positions.emplace_back(p.world * glm::vec4(v.position, 1));
            return positions;
        };
        const auto farthestFromOther = [](const std::vector<glm::vec3>& from,
                                          const std::vector<glm::vec3>& to) {
            double worst = 0.0;
            for (const glm::vec3& p : from) {
                double nearest = 1e30;
                for (const glm::vec3& q : to)
                    nearest = std::min(nearest, static_cast<double>(glm::length(p - q)));
                worst = std::max(worst, nearest);
            }
            return worst;
        };
        const auto a = worldPositions(exact.primitives[0]), b = worldPositions(quantized.primitives[0]);
        const double worst = std::max(farthestFromOther(a, b), farthestFromOther(b, a));
        // Positions are 16-bit steps (3.6e-6 x 100 units each); the weights are keyed as 8-bit normalized
        // bytes, half a step of 1/255 each, on two targets that move a vertex 2 units at most.
        const double bound = t == 0.0 ? 1e-4 : 1e-4 + 2 * 2.0 * 0.5 / 255;
        std::cout << "AnimatedMorphCube at " << t << " s: quantized vs float, worst " << worst
                  << " units (bound " << bound << ")\n";
        EXPECT_LT(worst, bound) << "t = " << t;
        EXPECT_GT(exact.boundsMax.y - exact.boundsMin.y, 0.0f);
    }
}

} // namespace
} // namespace texgraph
