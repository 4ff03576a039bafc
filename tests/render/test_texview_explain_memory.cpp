// texgraph-view --explain's last lines: what each step of the load took, and the device memory the scene
// holds by use. Against closed forms: a base colour texture of 512 x 512 instead of 64 x 64 adds its mip
// chain's bytes (4 per texel, 4/3 for the chain) to the textures; the render targets of a W x H picture
// are its RGBA8 colour and 32-bit depth, and under a tone curve also the half-float scene and its depth.
#include "quad_scene.hpp"
#include "run_program.hpp"

#include <gtest/gtest.h>
#include <regex>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;

struct Memory {
    double total = -1, textures = -1, targets = -1, meshes = -1;
    std::string times;
};

Memory explainedMemory(const fs::path& dir, int textureSize, const std::string& curve) {
    QuadScene scene = texturedQuadScene(dir);
    writeSolidImage(dir / "base.png", {0.9f, 0.6f, 0.1f, 1.0f}, textureSize); // in place of its 8 x 8
    const fs::path file = writeQuadScene(dir, scene);
    const auto run = runProgram("texgraph-view",
                                {file.string(), "--size", "256x128", "--explain", "--tonemap", curve, "--out",
                                 (dir / "view.png").string()},
                                {{"TEXGRAPH_VALIDATION", "1"}});
    EXPECT_EQ(run.exitCode, 0) << run.output;
    Memory memory;
    std::smatch match;
    const std::regex line(
        "device memory: ([0-9.]+) MiB: textures ([0-9.]+) MiB, render targets ([0-9.]+) MiB, "
        "meshes ([0-9.]+) MiB, other ([0-9.]+) MiB");
    if (std::regex_search(run.output, match, line)) {
        memory.total = std::stod(match[1]), memory.textures = std::stod(match[2]);
        memory.targets = std::stod(match[3]), memory.meshes = std::stod(match[4]);
    }
    const std::regex times(
        "times: load [0-9]+ ms, environment [0-9]+ ms, device [0-9]+ ms, upload [0-9]+ ms, "
        "compile [0-9]+ ms");
    if (std::regex_search(run.output, match, times)) memory.times = match[0];
    EXPECT_FALSE(memory.times.empty()) << run.output;
    EXPECT_GE(memory.total, 0.0) << run.output;
    return memory;
}

TEST(TexviewExplain, DeviceMemoryByUseAndTheLoadsTimes) {
    const fs::path dir = freshOutputDirectory("texview-explain-memory");
    fs::create_directories(dir / "small");
    fs::create_directories(dir / "large");
    const Memory small = explainedMemory(dir / "small", 64, "neutral");
    const Memory large = explainedMemory(dir / "large", 512, "neutral");
    const Memory clamped = explainedMemory(dir / "large", 512, "none");
    const double mib = 1024.0 * 1024.0;
    const double chainGrowth = (512.0 * 512.0 - 64.0 * 64.0) * 4.0 * 4.0 / 3.0 / mib;
    EXPECT_NEAR(large.textures - small.textures, chainGrowth, 0.05 * chainGrowth + 0.02)
        << small.textures << " MiB and " << large.textures << " MiB of textures";
    const double picture = 256.0 * 128.0 * (4 + 4) / mib, toneTarget = 256.0 * 128.0 * (8 + 4) / mib;
    EXPECT_NEAR(clamped.targets, picture, 0.02 + 0.05 * picture);
    EXPECT_NEAR(large.targets, picture + toneTarget, 0.02 + 0.05 * (picture + toneTarget));
    EXPECT_LT(large.meshes, 0.01) << "one quad (a few hundred bytes: 0.00 MiB)";
    EXPECT_NEAR(large.total, large.textures + large.targets + large.meshes, 0.05);
}

} // namespace
} // namespace texgraph::testing
