// texgraph-view --window on a virtual X display (Xvfb), driven by xdotool as a user would: the window
// appears, F12 writes what it shows, which is the image a headless run writes; dragging orbits, keys switch
// the debug view, the shading (each a new set of techniques through the pass graph) and the file's camera,
// resizing makes the images anew at the new size, Escape closes it cleanly, and while nothing changes it
// draws nothing; Space plays an animated scene and pauses it, quiet again once paused; V steps through
// the material variants, each as a headless --variant draws it. Skips, saying why,
// where Xvfb or xdotool is not installed.
#include "gltf_builder.hpp"
#include "quad_scene.hpp"
#include "run_program.hpp"
#include "texgraph/image_io.hpp"
#include "xdnd_drop.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

bool installed(const char* program) {
    return std::system((std::string("command -v ") + program + " > /dev/null 2>&1").c_str()) == 0;
}

// Xvfb on a display it picks itself (-displayfd), until destroyed.
class VirtualDisplay {
public:
    explicit VirtualDisplay(const fs::path& log) {
        int fds[2];
        if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
        server_ = std::make_unique<StartedProgram>(
            "/usr/bin/Xvfb",
            std::vector<std::string>{"-displayfd", std::to_string(fds[1]), "-screen", "0", "800x600x24",
                                     "-nolisten", "tcp"},
            log);
        close(fds[1]);
        std::string number;
        char c = 0;
        while (read(fds[0], &c, 1) == 1 && c != '\n')
            number += c;
        close(fds[0]);
        name_ = ":" + number;
    }
    const std::string& name() const { return name_; }
    bool ok() const { return name_.size() > 1; }

private:
    std::unique_ptr<StartedProgram> server_;
    std::string name_;
};

// The first line xdotool prints (a window id), empty when it fails.
std::string xdotoolOutput(const std::string& arguments) {
    std::string line;
    if (FILE* pipe = popen(("xdotool " + arguments + " 2>/dev/null").c_str(), "r")) {
        char buffer[64];
        if (fgets(buffer, sizeof buffer, pipe)) line = buffer;
        pclose(pipe);
    }
    while (!line.empty() && (line.back() == '\n' || line.back() == ' '))
        line.pop_back();
    return line;
}

int xdotool(const std::string& arguments) {
    return std::system(("xdotool " + arguments + " > /dev/null 2>&1").c_str());
}

// Presses F12 and waits for the screenshot; returns it (empty after 30 s without one).
Image screenshot(const fs::path& file) {
    fs::remove(file);
    xdotool("key F12");
    for (int i = 0; i < 300 && !fs::exists(file); ++i)
        std::this_thread::sleep_for(100ms);
    if (!fs::exists(file)) return {};
    return readImage(file, ColorSpace::Srgb);
}

// The CPU time a process has used, all its threads together (utime + stime of /proc/PID/stat), in seconds.
double cpuSeconds(int pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::istringstream fields(text.substr(text.rfind(')') + 2)); // after "pid (comm) "
    std::string field;
    double ticks = 0.0;
    for (int index = 3; index <= 15 && fields >> field; ++index)
        if (index >= 14) ticks += std::stod(field);
    return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

double meanDifference(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height) return 1.0;
    double sum = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        sum += std::abs(a.pixels[i] - b.pixels[i]);
    return sum / static_cast<double>(a.pixels.size());
}

double maxDifference(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height) return 1.0;
    double worst = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        worst = std::max(worst, static_cast<double>(std::abs(a.pixels[i] - b.pixels[i])));
    return worst;
}

// What a headless texgraph-view SCENE --out OUT `arguments` writes, validation on, as sRGB bytes.
Image headlessPicture(const fs::path& scene, const fs::path& out, const std::vector<std::string>& arguments) {
    std::vector<std::string> all{scene.string(), "--out", out.string()};
    all.insert(all.end(), arguments.begin(), arguments.end());
    const auto run = runProgram("texgraph-view", all, {{"TEXGRAPH_VALIDATION", "1"}});
    EXPECT_EQ(run.exitCode, 0) << run.output;
    return readImage(out, ColorSpace::Srgb);
}

// texgraph-view --window on a virtual display of its own, SCENE --window --screenshot SHOT and `arguments`,
// with validation on; its window found by its title and focused. `failure` says which step failed, if one
// did. DISPLAY is this display's until it is destroyed. The panel is off unless `arguments` name --panel:
// the screenshots are then the headless pictures.
struct ViewerWindow {
    ViewerWindow(const fs::path& dir, const fs::path& scene, const std::vector<std::string>& arguments)
        : display(dir / "xvfb.log"), shot(dir / "shot.png"), log(dir / "texview.log") {
        if (!display.ok()) {
            failure = "Xvfb did not start";
            return;
        }
        setenv("DISPLAY", display.name().c_str(), 1);
        setenv("TEXGRAPH_VALIDATION", "1", 1);
        std::vector<std::string> all{scene.string(), "--window", "--screenshot", shot.string()};
        all.insert(all.end(), arguments.begin(), arguments.end());
        if (std::find(arguments.begin(), arguments.end(), "--panel") == arguments.end())
            all.insert(all.end(), {"--panel", "off"});
        viewer = std::make_unique<StartedProgram>("texgraph-view", all, log);
        // Without a window manager there is no "active window": the window is named by its id throughout.
        window = xdotoolOutput("search --sync --name '^texgraph-view - " + scene.filename().string() + "$'");
        if (window.empty())
            failure = "the window did not appear";
        else if (xdotool("windowfocus --sync " + window) != 0)
            failure = "the window could not be focused";
    }
    ~ViewerWindow() { unsetenv("DISPLAY"); }
    VirtualDisplay display;
    fs::path shot, log;
    std::unique_ptr<StartedProgram> viewer;
    std::string window, failure;
};

// Escape closes the window: the viewer exits 0 within 10 s, and its log holds no validation message and no
// error.
void expectEscapeClosesCleanly(StartedProgram& viewer, const fs::path& log) {
    xdotool("key Escape");
    for (int i = 0; i < 100 && viewer.running(); ++i)
        std::this_thread::sleep_for(100ms);
    EXPECT_FALSE(viewer.running()) << "Escape did not close the window";
    EXPECT_EQ(viewer.exitCode(), 0);
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    for (const char* bad : {"Validation Error", "Validation Warning", "VUID-", "error"})
        EXPECT_EQ(text.str().find(bad), std::string::npos) << text.str();
}

// Every window test needs a virtual display and a way to drive it; without them each one skips, saying why.
class TexviewWindow : public ::testing::Test {
protected:
    void SetUp() override {
        if (!installed("Xvfb") || !installed("xdotool"))
            GTEST_SKIP() << "Xvfb or xdotool is not installed (Debian packages xvfb, xdotool)";
    }
};

TEST_F(TexviewWindow, OpensDrawsFollowsInputResizesAndCloses) {
    const auto dir = freshOutputDirectory("texview-window");
    writeSolidImage(dir / "checker.png", {0.9f, 0.6f, 0.1f, 1.0f});
    QuadScene scene;
    scene.images = {{{"uri", "checker.png"}}};
    scene.textures = {{{"source", 0}}};
    scene.materials = {
        {{"pbrMetallicRoughness",
          {{"baseColorTexture", {{"index", 0}}}, {"metallicFactor", 0.2}, {"roughnessFactor", 0.4}}}}};
    scene.quads = {{0, {0, 0, 0}}};
    // A camera of the file's, 3 units in front of the quad (the window's aspect ratio).
    scene.extra = {
        {"cameras", {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}}}};
    scene.extraNodes = {{{"camera", 0}, {"translation", {0, 0, 3}}}};
    const fs::path file = writeQuadScene(dir, scene);

    // What a headless run writes at the window's size.
    const auto headless = runProgram(
        "texgraph-view", {file.string(), "--size", "320x240", "--out", (dir / "headless.png").string()},
        {{"TEXGRAPH_VALIDATION", "1"}});
    ASSERT_EQ(headless.exitCode, 0) << headless.output;
    const auto throughCamera = runProgram(
        "texgraph-view",
        {file.string(), "--size", "320x240", "--camera", "0", "--out", (dir / "camera.png").string()},
        {{"TEXGRAPH_VALIDATION", "1"}});
    ASSERT_EQ(throughCamera.exitCode, 0) << throughCamera.output;

    ViewerWindow viewer(dir, file, {"--size", "320x240"});
    ASSERT_TRUE(viewer.failure.empty()) << viewer.failure;
    const fs::path& shot = viewer.shot;
    const std::string& window = viewer.window;

    const Image first = screenshot(shot);
    ASSERT_FALSE(first.empty()) << "no screenshot";
    const Image expected = readImage(dir / "headless.png", ColorSpace::Srgb);
    std::cout << "window vs headless: max " << maxDifference(first, expected) * 255 << "/255\n";
    EXPECT_LE(maxDifference(first, expected), 1.0 / 255 + 1e-6) << "the window shows the headless image";

    // Quiet when idle: nothing changes, so nothing is drawn (drawing continuously here takes a core).
    const double cpuBefore = cpuSeconds(viewer.viewer->pid());
    std::this_thread::sleep_for(2s);
    const double idleCpu = cpuSeconds(viewer.viewer->pid()) - cpuBefore;
    std::cout << "idle: " << idleCpu << " s of CPU in 2 s\n";
    EXPECT_LT(idleCpu, 0.4) << "the viewer draws while nothing changes";

    // Drag with the left button: the view orbits.
    xdotool("mousemove --window " + window + " 160 120");
    std::this_thread::sleep_for(200ms);
    xdotool("mousedown 1");
    for (int x = 170; x <= 260; x += 30) {
        std::this_thread::sleep_for(100ms);
        xdotool("mousemove --window " + window + " " + std::to_string(x) + " 110");
    }
    xdotool("mouseup 1");
    const Image orbited = screenshot(shot);
    EXPECT_GT(meanDifference(orbited, first), 0.01) << "dragging changed nothing";

    // d: the next debug view (base colour), unlit.
    xdotool("key d");
    const Image debug = screenshot(shot);
    EXPECT_GT(meanDifference(debug, orbited), 0.01) << "the debug view key changed nothing";

    // Shift+d: back to the shaded view; s: classic shading, another technique per material.
    xdotool("key shift+d");
    const Image shaded = screenshot(shot);
    EXPECT_LE(maxDifference(shaded, orbited), 1.0 / 255 + 1e-6) << "back to the shaded view";
    xdotool("key s");
    const Image classic = screenshot(shot);
    EXPECT_GT(meanDifference(classic, shaded), 0.01) << "the shading key changed nothing";

    // s again, then c: the file's camera, as a headless --camera 0 draws it; c again: the orbit camera.
    xdotool("key s");
    xdotool("key c");
    const Image camera = screenshot(shot);
    EXPECT_LE(maxDifference(camera, readImage(dir / "camera.png", ColorSpace::Srgb)), 1.0 / 255 + 1e-6)
        << "the camera key shows the file's camera";
    xdotool("key c");
    EXPECT_LE(maxDifference(screenshot(shot), shaded), 1.0 / 255 + 1e-6) << "back to the orbit camera";

    // A new size: the next frame fills it.
    xdotool("windowsize " + window + " 400 300");
    std::this_thread::sleep_for(500ms);
    const Image resized = screenshot(shot);
    EXPECT_EQ(resized.width, 400);
    EXPECT_EQ(resized.height, 300);

    expectEscapeClosesCleanly(*viewer.viewer, viewer.log);
}

// A quad moved by a node animation, 2 units along +x over 2 s.
fs::path animatedQuad(const fs::path& dir) {
    GltfBuilder b;
    nlohmann::json& d = b.document();
    const int position = b.accessor<float>({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, 5126, "VEC3");
    const int indices = b.accessor<std::uint16_t>({0, 1, 2, 0, 2, 3}, 5123, "SCALAR");
    const int times = b.accessor<float>({0, 2}, 5126, "SCALAR");
    const int values = b.accessor<float>({0, 0, 0, 2, 0, 0}, 5126, "VEC3");
    d["materials"] =
        nlohmann::json::array({{{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.8, 0.3, 1}}}}}});
    d["meshes"] = nlohmann::json::array(
        {{{"primitives",
           nlohmann::json::array(
               {{{"attributes", {{"POSITION", position}}}, {"indices", indices}, {"material", 0}}})}}});
    d["nodes"] = nlohmann::json::array({{{"mesh", 0}}});
    d["scenes"] = nlohmann::json::array({{{"nodes", {0}}}});
    d["animations"] = nlohmann::json::array(
        {{{"samplers", {{{"input", times}, {"output", values}}}},
          {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}}});
    return b.write(dir, "animated");
}

TEST_F(TexviewWindow, SpacePlaysAndPausesTheAnimation) {
    const auto dir = freshOutputDirectory("texview-window-animation");
    const fs::path file = animatedQuad(dir);
    const auto headless = runProgram(
        "texgraph-view",
        {file.string(), "--size", "160x120", "--time", "0.25", "--out", (dir / "headless.png").string()},
        {{"TEXGRAPH_VALIDATION", "1"}});
    ASSERT_EQ(headless.exitCode, 0) << headless.output;

    ViewerWindow viewer(dir, file, {"--size", "160x120", "--time", "0.25"});
    ASSERT_TRUE(viewer.failure.empty()) << viewer.failure;
    const fs::path& shot = viewer.shot;

    // Paused at --time until Space: the headless pose at that time, framed alike.
    const Image first = screenshot(shot);
    ASSERT_FALSE(first.empty()) << "no screenshot";
    EXPECT_LE(maxDifference(first, readImage(dir / "headless.png", ColorSpace::Srgb)), 1.0 / 255 + 1e-6)
        << "the window opens on the pose --time asks for";

    xdotool("key space");
    std::this_thread::sleep_for(700ms);
    const Image playing = screenshot(shot);
    EXPECT_GT(meanDifference(playing, first), 0.005) << "Space did not play the animation";

    xdotool("key space");
    std::this_thread::sleep_for(300ms);
    const Image paused = screenshot(shot);
    const double cpuBefore = cpuSeconds(viewer.viewer->pid());
    std::this_thread::sleep_for(2s);
    const double idleCpu = cpuSeconds(viewer.viewer->pid()) - cpuBefore;
    std::cout << "paused: " << idleCpu << " s of CPU in 2 s\n";
    EXPECT_LT(idleCpu, 0.4) << "the viewer draws while paused";
    EXPECT_LE(maxDifference(screenshot(shot), paused), 1e-6) << "the pose moved while paused";

    expectEscapeClosesCleanly(*viewer.viewer, viewer.log);
}

TEST_F(TexviewWindow, VStepsThroughTheMaterialVariants) {
    const auto dir = freshOutputDirectory("texview-window-variants");
    const fs::path file = writeVariantQuadScene(dir);
    std::vector<Image> expected;
    for (const char* variant : {"", "red", "blue"}) {
        std::vector<std::string> arguments{"--size", "160x120"};
        if (*variant) arguments.insert(arguments.end(), {"--variant", variant});
        expected.push_back(
            headlessPicture(file, dir / (std::string("headless-") + variant + ".png"), arguments));
        ASSERT_FALSE(expected.back().empty());
    }

    ViewerWindow viewer(dir, file, {"--size", "160x120"});
    ASSERT_TRUE(viewer.failure.empty()) << viewer.failure;
    const fs::path& shot = viewer.shot;
    EXPECT_LE(maxDifference(screenshot(shot), expected[0]), 1.0 / 255 + 1e-6) << "the file's materials";
    xdotool("key v");
    EXPECT_LE(maxDifference(screenshot(shot), expected[1]), 1.0 / 255 + 1e-6) << "V: variant red";
    xdotool("key v");
    EXPECT_LE(maxDifference(screenshot(shot), expected[2]), 1.0 / 255 + 1e-6) << "V: variant blue";
    xdotool("key v");
    EXPECT_LE(maxDifference(screenshot(shot), expected[0]), 1.0 / 255 + 1e-6)
        << "V: the file's materials again";

    expectEscapeClosesCleanly(*viewer.viewer, viewer.log);
}

// T steps through the tone curves and = / - change the exposure by half a stop: each screenshot is what a
// headless run with that --tonemap and --exposure writes.
TEST_F(TexviewWindow, TStepsThroughTheToneCurvesAndPlusRaisesTheExposure) {
    const auto dir = freshOutputDirectory("texview-window-tone-curves");
    const fs::path file = writeVariantQuadScene(dir);
    const auto headless = [&](const std::string& curve, const std::string& exposure) {
        return headlessPicture(file, dir / ("headless-" + curve + "-" + exposure + ".png"),
                               {"--size", "160x120", "--tonemap", curve, "--exposure", exposure});
    };
    const Image neutral = headless("neutral", "1"), aces = headless("aces", "1"), agx = headless("agx", "1"),
                none = headless("none", "1"), brighter = headless("neutral", "2");
    EXPECT_GT(maxDifference(neutral, aces), 4.0 / 255) << "the curves differ on this scene";
    EXPECT_GT(maxDifference(neutral, none), 4.0 / 255);

    ViewerWindow viewer(dir, file, {"--size", "160x120"});
    ASSERT_TRUE(viewer.failure.empty()) << viewer.failure;
    const fs::path& shot = viewer.shot;
    EXPECT_LE(maxDifference(screenshot(shot), neutral), 1.0 / 255 + 1e-6) << "neutral, the default";
    for (const auto& [expected, name] : {std::pair{&aces, "aces"}, std::pair{&agx, "agx"},
                                         std::pair{&none, "none"}, std::pair{&neutral, "neutral again"}}) {
        xdotool("key t");
        EXPECT_LE(maxDifference(screenshot(shot), *expected), 1.0 / 255 + 1e-6) << "T: " << name;
    }
    xdotool("key equal");
    xdotool("key equal");
    EXPECT_LE(maxDifference(screenshot(shot), brighter), 1.0 / 255 + 1e-6) << "= twice: one stop brighter";
    expectEscapeClosesCleanly(*viewer.viewer, viewer.log);
}

// The panel (Dear ImGui) over the picture: where it is drawn the screenshot differs from the headless
// picture, everywhere else it is that picture; Tab hides it (the screenshot is then the headless picture
// again) and shows it; a drag that starts on the panel leaves the camera where it is, one beside it orbits;
// T changes the tone curve under the panel as without it. Idle with the panel shown, nothing is drawn.
TEST_F(TexviewWindow, ThePanelDrawsOverThePictureTabHidesItAndItKeepsTheMouse) {
    const auto dir = freshOutputDirectory("texview-window-panel");
    const fs::path file = writeVariantQuadScene(dir);
    const auto headless = [&](const std::string& curve) {
        return headlessPicture(file, dir / ("headless-" + curve + ".png"),
                               {"--size", "480x360", "--tonemap", curve});
    };
    const Image neutral = headless("neutral"), aces = headless("aces");

    ViewerWindow viewer(dir, file, {"--size", "480x360", "--panel", "on"});
    ASSERT_TRUE(viewer.failure.empty()) << viewer.failure;
    const fs::path& shot = viewer.shot;
    // The panel opens at the top left, 330 pixels wide and under 340 high: what it covers, and the rest.
    const auto differing = [&](const Image& a, const Image& b, bool insidePanel) {
        int count = 0;
        for (int y = 0; y < a.height; ++y)
            for (int x = 0; x < a.width; ++x) {
                if ((x < 350 && y < 350) != insidePanel) continue;
                float worst = 0.0f;
                for (int c = 0; c < 3; ++c)
                    worst = std::max(worst, std::abs(a.at(x, y, c) - b.at(x, y, c)));
                count += worst > 1.5f / 255;
            }
        return count;
    };
    const Image withPanel = screenshot(shot);
    ASSERT_FALSE(withPanel.empty());
    const int covered = differing(withPanel, neutral, true);
    std::cout << "panel: " << covered << " pixels drawn over the picture\n";
    EXPECT_GT(covered, 20000) << "the panel is drawn";
    EXPECT_EQ(differing(withPanel, neutral, false), 0) << "beside the panel, the headless picture";

    xdotool("key Tab");
    EXPECT_LE(maxDifference(screenshot(shot), neutral), 1.0 / 255 + 1e-6) << "Tab hides the panel";
    xdotool("key Tab");
    const Image shownAgain = screenshot(shot); // its frame time changes: compared by place
    EXPECT_GT(differing(shownAgain, neutral, true), 20000) << "Tab shows it again";
    EXPECT_EQ(differing(shownAgain, neutral, false), 0);
    xdotool("key t");
    EXPECT_EQ(differing(screenshot(shot), aces, false), 0) << "T: ACES beside the panel";
    EXPECT_GT(differing(screenshot(shot), withPanel, true), 0) << "the panel names the new curve";
    xdotool("key t key t key t"); // agx, none, neutral again

    // A drag over the panel's title bar moves the panel, not the camera: beside the panel's old and new
    // places the picture is unchanged.
    const auto drag = [&](int x0, int y0, int x1, int y1) {
        xdotool("mousemove --window " + viewer.window + " " + std::to_string(x0) + " " + std::to_string(y0));
        std::this_thread::sleep_for(200ms);
        xdotool("mousedown 1");
        for (int step = 1; step <= 4; ++step) {
            std::this_thread::sleep_for(100ms);
            xdotool("mousemove --window " + viewer.window + " " + std::to_string(x0 + (x1 - x0) * step / 4) +
                    " " + std::to_string(y0 + (y1 - y0) * step / 4));
        }
        xdotool("mouseup 1");
    };
    drag(100, 16, 110, 20);
    const Image dragged = screenshot(shot);
    int unchanged = 0, compared = 0;
    for (int y = 0; y < 360; ++y)
        for (int x = 360; x < 480; ++x, ++compared)
            unchanged += std::abs(dragged.at(x, y, 1) - neutral.at(x, y, 1)) <= 1.5f / 255;
    EXPECT_EQ(unchanged, compared) << "a drag on the panel orbited the camera";
    drag(360, 330, 470, 330);
    EXPECT_GT(differing(screenshot(shot), dragged, false), 1000) << "a drag beside the panel orbits";
    xdotool("key r");

    const double cpuBefore = cpuSeconds(viewer.viewer->pid());
    std::this_thread::sleep_for(2s);
    const double idleCpu = cpuSeconds(viewer.viewer->pid()) - cpuBefore;
    std::cout << "panel shown, idle: " << idleCpu << " s of CPU in 2 s\n";
    EXPECT_LT(idleCpu, 0.4) << "the viewer draws while idle";
    expectEscapeClosesCleanly(*viewer.viewer, viewer.log);
}

// Files dropped on the window (XDND, as a file manager drops them): a bad .gltf leaves the scene as it was
// and says why; a good one replaces the scene; an image file replaces the environment and is shown behind
// the scene. Each screenshot is what a headless run of that scene and environment writes.
TEST_F(TexviewWindow, DroppedFilesReplaceTheSceneOrTheEnvironmentAndABadOneChangesNothing) {
    const auto dir = freshOutputDirectory("texview-window-drop");
    const fs::path first = writeVariantQuadScene(dir / "first");
    fs::create_directories(dir / "second");
    const fs::path second = writeQuadScene(dir / "second", texturedQuadScene(dir / "second"));
    std::ofstream(dir / "bad.gltf") << "{\"asset\": {\"version\": \"2.0\"}, \"scenes\": [{\"nodes\": [7]}]}";
    writeSky(dir / "sky.exr", 16, 8, [](int, int) { return glm::vec4(0.9f, 0.3f, 0.1f, 1.0f); });
    const auto headless = [&](const fs::path& scene, std::vector<std::string> extra) {
        extra.insert(extra.begin(), {"--size", "160x120", "--env-size", "32"});
        return headlessPicture(
            scene, dir / (scene.parent_path().filename().string() + std::to_string(extra.size()) + ".png"),
            extra);
    };
    const Image firstPicture = headless(first, {}), secondPicture = headless(second, {});
    // A dropped environment is shown behind the scene, as --env shows it (the window opened with the
    // procedural sky, whose background is the clear colour, and no --background).
    const Image underSky = headless(second, {"--env", (dir / "sky.exr").string()});
    EXPECT_GT(maxDifference(firstPicture, secondPicture), 8.0 / 255) << "the two scenes differ";
    EXPECT_GT(maxDifference(secondPicture, underSky), 8.0 / 255)
        << "the two environments light it differently";

    ViewerWindow viewer(dir, first, {"--size", "160x120", "--env-size", "32"});
    ASSERT_TRUE(viewer.failure.empty()) << viewer.failure;
    const fs::path& shot = viewer.shot;
    // A dropped file is read on a thread of its own: each screenshot waits until the window has said what
    // became of it.
    const auto logText = [&] {
        std::ifstream in(viewer.log);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    const auto waitForLog = [&](const std::string& text) {
        for (int i = 0; i < 300 && logText().find(text) == std::string::npos; ++i)
            std::this_thread::sleep_for(100ms);
    };
    EXPECT_LE(maxDifference(screenshot(shot), firstPicture), 1.0 / 255 + 1e-6) << "the first scene";
    EXPECT_EQ(dropFilesOnWindow(viewer.window, {dir / "bad.gltf"}), "");
    waitForLog("bad.gltf");
    EXPECT_LE(maxDifference(screenshot(shot), firstPicture), 1.0 / 255 + 1e-6)
        << "a bad file changes nothing";
    EXPECT_EQ(dropFilesOnWindow(viewer.window, {second}), "");
    waitForLog("opened " + second.string());
    EXPECT_LE(maxDifference(screenshot(shot), secondPicture), 1.0 / 255 + 1e-6) << "the dropped scene";
    EXPECT_EQ(dropFilesOnWindow(viewer.window, {dir / "sky.exr"}), "");
    waitForLog("opened " + (dir / "sky.exr").string());
    EXPECT_LE(maxDifference(screenshot(shot), underSky), 1.0 / 255 + 1e-6) << "the dropped environment";

    xdotool("key Escape");
    for (int i = 0; i < 100 && viewer.viewer->running(); ++i)
        std::this_thread::sleep_for(100ms);
    EXPECT_EQ(viewer.viewer->exitCode(), 0);
    std::ifstream in(viewer.log);
    const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(log.find("bad.gltf"), std::string::npos) << "the bad file's error names it\n" << log;
    EXPECT_NE(log.find("opened " + second.string()), std::string::npos) << log;
    for (const char* bad : {"Validation Error", "Validation Warning", "VUID-"})
        EXPECT_EQ(log.find(bad), std::string::npos) << log;
}

// --msaa 4 in the window: the multisampled picture is resolved before the panel is drawn over it and before
// it is shown; the screenshot is the headless --msaa 4 picture, and the panel's corner only differs.
TEST_F(TexviewWindow, MultisampledPicturesAreTheHeadlessOnesUnderThePanel) {
    const auto dir = freshOutputDirectory("texview-window-msaa");
    const fs::path file = writeVariantQuadScene(dir);
    const Image expected = headlessPicture(file, dir / "headless.png", {"--size", "400x300", "--msaa", "4"});
    ASSERT_FALSE(expected.empty());
    {
        ViewerWindow viewer(dir, file, {"--size", "400x300", "--msaa", "4"});
        ASSERT_TRUE(viewer.failure.empty()) << viewer.failure;
        EXPECT_LE(maxDifference(screenshot(viewer.shot), expected), 1.0 / 255 + 1e-6);
        expectEscapeClosesCleanly(*viewer.viewer, viewer.log);
    }
    ViewerWindow viewer(dir, file, {"--size", "400x300", "--msaa", "4", "--panel", "on"});
    ASSERT_TRUE(viewer.failure.empty()) << viewer.failure;
    const Image shot = screenshot(viewer.shot);
    ASSERT_FALSE(shot.empty());
    double worstBeside = 0.0;
    for (int y = 0; y < 300; ++y)
        for (int x = 360; x < 400; ++x)
            for (int c = 0; c < 3; ++c)
                worstBeside = std::max(
                    worstBeside, static_cast<double>(std::abs(shot.at(x, y, c) - expected.at(x, y, c))));
    EXPECT_LE(worstBeside, 1.0 / 255 + 1e-6) << "beside the panel, the multisampled picture";
    EXPECT_GT(maxDifference(shot, expected), 0.2) << "the panel is drawn";
    expectEscapeClosesCleanly(*viewer.viewer, viewer.log);
}

// The material extensions in the window: ClearCoatTest, SpecularTest and TransmissionTest (clear coats,
// specular weights and colours, transmission) drawn by the window are their headless pictures, opaque as
// they are (a blended or masked material's alpha is not the screenshot's). Skipped without ../shared.
TEST_F(TexviewWindow, TheMaterialExtensionsModelsDrawAsHeadless) {
    const fs::path models = fs::path(TEXGRAPH_SHARED_DIR) / "assets" / "models";
    if (!fs::exists(models)) GTEST_SKIP() << models.string() << ": ../shared is absent";
    for (const char* name : {"ClearCoatTest", "SpecularTest", "TransmissionTest"}) {
        SCOPED_TRACE(name);
        const auto dir = freshOutputDirectory(std::string("texview-window-") + name);
        const fs::path file = models / name / "glTF" / (std::string(name) + ".gltf");
        const std::vector<std::string> arguments{"--size", "320x240", "--env-size", "64"};
        const Image expected = headlessPicture(file, dir / "headless.png", arguments);
        ASSERT_FALSE(expected.empty());
        ViewerWindow viewer(dir, file, arguments);
        ASSERT_TRUE(viewer.failure.empty()) << viewer.failure;
        EXPECT_LE(maxDifference(screenshot(viewer.shot), expected), 1.0 / 255 + 1e-6);
        expectEscapeClosesCleanly(*viewer.viewer, viewer.log);
    }
}

// ] turns the environment by 15 degrees: six presses draw what --env-rotation 90 draws headless.
TEST_F(TexviewWindow, BracketsTurnTheEnvironment) {
    const auto dir = freshOutputDirectory("texview-window-environment-turn");
    const fs::path file = writeVariantQuadScene(dir);
    writeSky(dir / "sky.exr", 32, 16,
             [](int x, int) { return glm::vec4(static_cast<float>(x) / 31.0f, 0.3f, 0.3f, 1.0f); });
    const std::vector<std::string> common{"--size",     "160x120", "--env", (dir / "sky.exr").string(),
                                          "--env-size", "32"};
    const auto headless = [&](const std::string& rotation) {
        std::vector<std::string> arguments = common;
        arguments.insert(arguments.end(), {"--env-rotation", rotation});
        return headlessPicture(file, dir / ("headless-" + rotation + ".png"), arguments);
    };
    const Image still = headless("0"), turned = headless("90");
    EXPECT_GT(maxDifference(still, turned), 8.0 / 255) << "the turn shows";
    ViewerWindow viewer(dir, file, common);
    ASSERT_TRUE(viewer.failure.empty()) << viewer.failure;
    EXPECT_LE(maxDifference(screenshot(viewer.shot), still), 1.0 / 255 + 1e-6);
    for (int press = 0; press < 6; ++press)
        xdotool("key bracketright");
    EXPECT_LE(maxDifference(screenshot(viewer.shot), turned), 1.0 / 255 + 1e-6) << "] six times: 90 degrees";
    expectEscapeClosesCleanly(*viewer.viewer, viewer.log);
}

// A dropped file is read on a thread of its own: while an environment is prefiltered (256 per face, seconds
// on two cores) the window keeps answering, F12 included, and shows the environment it had; once read, the
// dropped one. Where the machine prefilters faster than one screenshot takes, only the end is checked.
TEST_F(TexviewWindow, TheWindowAnswersWhileADroppedFileLoads) {
    const auto dir = freshOutputDirectory("texview-window-drop-loading");
    const fs::path file = writeVariantQuadScene(dir);
    writeSky(dir / "sky.exr", 64, 32, [](int, int) { return glm::vec4(0.8f, 0.35f, 0.1f, 1.0f); });
    const std::vector<std::string> common{"--size", "160x120",     "--env-size",
                                          "256",    "--cache-dir", (dir / "cache").string()};
    const auto headless = [&](const std::string& name, std::vector<std::string> extra) {
        extra.insert(extra.end(), common.begin(), common.end());
        extra.back() = (dir / "headless-cache").string(); // the window's cache stays without the dropped sky
        return headlessPicture(file, dir / (name + ".png"), extra);
    };
    const Image before = headless("before", {});
    const Image after = headless("after", {"--env", (dir / "sky.exr").string()}); // shown behind, too
    EXPECT_GT(maxDifference(before, after), 8.0 / 255) << "the environments differ";

    ViewerWindow viewer(dir, file, common);
    ASSERT_TRUE(viewer.failure.empty()) << viewer.failure;
    EXPECT_LE(maxDifference(screenshot(viewer.shot), before), 1.0 / 255 + 1e-6);
    const auto logText = [&] {
        std::ifstream in(viewer.log);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    const std::string opened = "opened " + (dir / "sky.exr").string();
    EXPECT_EQ(dropFilesOnWindow(viewer.window, {dir / "sky.exr"}), "");
    const auto dropped = std::chrono::steady_clock::now();
    const Image during = screenshot(viewer.shot);
    const double answered = std::chrono::duration<double>(std::chrono::steady_clock::now() - dropped).count();
    if (logText().find(opened) == std::string::npos) {
        std::cout << "F12 answered " << answered << " s after the drop, while the environment loaded\n";
        EXPECT_LE(maxDifference(during, before), 1.0 / 255 + 1e-6) << "the former environment, meanwhile";
    } else {
        std::cout
            << "the dropped environment loaded before a screenshot could be taken; only the end is checked\n";
    }
    for (int i = 0; i < 300 && logText().find(opened) == std::string::npos; ++i)
        std::this_thread::sleep_for(100ms);
    ASSERT_NE(logText().find(opened), std::string::npos) << logText();
    EXPECT_LE(maxDifference(screenshot(viewer.shot), after), 1.0 / 255 + 1e-6) << "the dropped environment";
    expectEscapeClosesCleanly(*viewer.viewer, viewer.log);
}

} // namespace
} // namespace texgraph::testing
