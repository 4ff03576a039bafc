#include "options.hpp"

#include "program.hpp"
#include "texgraph/environment_sources.hpp"
#include "texgraph/error.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/view_frame.hpp"

#include <cmath>
#include <functional>
#include <sstream>

namespace texview {
namespace {

// Usage errors are found while parsing, so that they exit 2 like every other usage error.
CLI::Validator checkedBy(std::function<bool(const std::string&)> valid, std::string message) {
    return CLI::Validator(
        [valid = std::move(valid), message = std::move(message)](std::string& text) {
            return valid(text) ? std::string() : message + ", got \"" + text + "\"";
        },
        "");
}

} // namespace

std::optional<std::array<float, 3>> parseBackgroundColor(const std::string& text) {
    std::array<float, 3> values{};
    char comma1 = 0, comma2 = 0;
    std::istringstream in(text);
    if (!(in >> values[0] >> comma1 >> values[1] >> comma2 >> values[2]) || comma1 != ',' || comma2 != ',' ||
        !in.eof())
        return std::nullopt;
    for (const float v : values)
        if (!(v >= 0.0f && v <= 1.0f)) return std::nullopt;
    return values;
}

std::optional<std::array<float, 3>> parseOrbit(const std::string& text) {
    std::array<float, 3> values{};
    char comma1 = 0, comma2 = 0;
    std::istringstream in(text);
    if (!(in >> values[0] >> comma1 >> values[1] >> comma2 >> values[2]) || comma1 != ',' || comma2 != ',' ||
        !in.eof() || !std::isfinite(values[0]) || !std::isfinite(values[1]) || !std::isfinite(values[2]) ||
        values[2] < 0.0f)
        return std::nullopt;
    return values;
}

int animationOf(const std::string& text, const texgraph::ViewScene& scene) {
    if (text == "all") return texgraph::kAllAnimations;
    if (text == "none") return texgraph::kNoAnimation;
    const int index = std::stoi(text); // the option's check has made sure it is a number
    if (index >= static_cast<int>(scene.animations.size()))
        throw texgraph::Error(scene.path.string() + ": has " + std::to_string(scene.animations.size()) +
                              " animations; --animation " + text + " does not exist");
    return index;
}

void addOptions(CLI::App& app, Options& o) {
    app.add_option("scene", o.scenePath, "A .gltf or .glb file")->required();
    app.add_option("--out", o.out, "Output image, .png or .exr (linear); default: <scene name>.png here")
        ->check(checkedBy(
            [](const std::string& text) {
                const auto extension = std::filesystem::path(text).extension();
                return extension == ".png" || extension == ".exr";
            },
            "expected a .png or .exr file"));
    app.add_option("--size", o.size, "Image size WxH")
        ->capture_default_str()
        ->check(texgraph::program::sizeCheck());
    auto* camera = app.add_option("--camera", o.cameraIndex, "Use the file's camera N (in scene order)")
                       ->check(CLI::NonNegativeNumber);
    app.add_option("--orbit", o.orbit,
                   "Orbit camera YAW,PITCH,DIST (degrees, degrees, scene units; DIST 0 frames)")
        ->excludes(camera)
        ->check(checkedBy([](const std::string& text) { return parseOrbit(text).has_value(); },
                          "expected YAW,PITCH,DIST (numbers, DIST not negative)"));
    app.add_option("--env", o.env, "procedural, a folder of cube faces (px, nx, ...), or an image file")
        ->capture_default_str();
    app.add_option("--env-size", o.envSize, "Cube face size the environment is prefiltered at")
        ->capture_default_str()
        ->check(CLI::IsMember({8, 16, 32, 64, 128, 256, 512}));
    app.add_option("--shading", o.shading, "pbr or classic")
        ->capture_default_str()
        ->check(CLI::IsMember({"pbr", "classic"}));
    app.add_option(
           "--debug-view", o.debugView,
           "none, base-color, normal, metallic, roughness, occlusion, emissive, uv0, uv1, or lightmap "
           "(the light map alone on white)")
        ->capture_default_str()
        ->check(
            checkedBy([](const std::string& text) { return texgraph::viewDebugFromName(text).has_value(); },
                      "unknown debug view"));
    app.add_option("--technique", o.techniques,
                   "MATERIAL=FILE.json replaces a material's technique (by name or index) with a technique "
                   "file; MATERIAL+=FILE.json appends the file's stages and passes to it. Repeatable")
        ->check(checkedBy([](const std::string& text) { return text.find('=') != std::string::npos; },
                          "expected MATERIAL=FILE or MATERIAL+=FILE"));
    app.add_option(
           "--lightmap", o.lightmap,
           "on: materials with a light map (MOZ_lightmap, as texgraph-bake writes) show base colour x "
           "its light, as stages; prelit: that product baked into one texture at load; off: the "
           "environment lights them")
        ->capture_default_str()
        ->check(CLI::IsMember({"on", "prelit", "off"}));
    app.add_option("--form", o.form,
                   "Each material's technique as one pass per draw (multitexture), one per stage, "
                   "combined in the framebuffer (multipass), or whichever of the two is faster for it, "
                   "measured at load (auto)")
        ->capture_default_str()
        ->check(CLI::IsMember({"multitexture", "multipass", "auto"}));
    app.add_option("--intermediate", o.intermediate,
                   "What the multipass form combines in: rgba8, rgba16f or rgba32f")
        ->capture_default_str()
        ->check(CLI::IsMember({"rgba8", "rgba16f", "rgba32f"}));
    app.add_option("--exposure", o.exposure, "Scale of the linear light, before the tone curve")
        ->capture_default_str()
        ->check(CLI::Range(1e-6f, 1e6f));
    app.add_option("--env-rotation", o.envRotation,
                   "Turn the environment about the scene's up axis by this many degrees (counter-clockwise "
                   "seen from above)")
        ->capture_default_str()
        ->check(CLI::Range(-3600.0f, 3600.0f));
    app.add_option("--env-intensity", o.envIntensity,
                   "Scale of the environment's light (its lighting, background and reflections)")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 1e4f));
    app.add_option("--msaa", o.msaa,
                   "Samples per pixel: 1, or 4 (multisampled edges, resolved into the picture)")
        ->capture_default_str()
        ->check(CLI::IsMember({1, 4}));
    app.add_option("--tonemap", o.toneMapper,
                   "The tone curve that brings light brighter than 1 into the picture: neutral (Khronos "
                   "PBR Neutral), aces, agx, or none (every stage value clamped to [0, 1], as fixed "
                   "function's). An .exr keeps the linear light, without a curve")
        ->capture_default_str()
        ->check(
            checkedBy([](const std::string& text) { return texgraph::toneMapperFromName(text).has_value(); },
                      "expected neutral, aces, agx or none"));
    app.add_option("--time", o.time,
                   "Pose the scene at this many seconds into its animations (each clamped to its keys); "
                   "default: the rest pose")
        ->check(CLI::Range(0.0f, 1e6f));
    app.add_option("--animation", o.animation, "Which animations --time plays: all, none, or an index")
        ->capture_default_str()
        ->check(checkedBy(
            [](const std::string& text) {
                return text == "all" || text == "none" ||
                       (!text.empty() && text.size() < 7 &&
                        text.find_first_not_of("0123456789") == std::string::npos);
            },
            "expected all, none or an animation index"));
    app.add_option(
           "--punctual-lights", o.punctualLights,
           "on: the file's KHR_lights_punctual lights light the pbr shading as well as the environment")
        ->capture_default_str()
        ->check(CLI::IsMember({"on", "off"}));
    app.add_option(
           "--background", o.background,
           "What the scene is drawn over: env (the environment), blur (it blurred) or R,G,B (a linear "
           "colour, each in [0, 1]); default: env when --env names one, else dark grey")
        ->check(checkedBy(
            [](const std::string& text) {
                return text == "env" || text == "blur" || parseBackgroundColor(text).has_value();
            },
            "expected env, blur or R,G,B with each in [0, 1]"));
    app.add_option("--variant", o.variant,
                   "KHR_materials_variants: draw the materials of this variant (a name or an index)");
    app.add_flag("--explain", o.explain, "Print the variants, passes and images the scene needs, and why");
    app.add_flag("--window", o.window,
                 "Open a window instead of writing an image (drag, scroll, keys: see docs/texview.md)")
        ->excludes(app.get_option("--out"))
        ->excludes(app.get_option("--camera"));
    app.add_option("--progress-after", o.progressAfter,
                   "Show the load's progress once it has taken this many seconds (0: always)")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 1e6f));
    app.add_flag("--report", o.report,
                 "Print what each step of the load took, the first frame and the steady frame's time")
        ->excludes(app.get_option("--window"));
    app.add_option("--panel", o.panel, "With --window: the on-screen panel, on or off (Tab toggles it)")
        ->capture_default_str()
        ->check(CLI::IsMember({"on", "off"}));
    app.add_option("--screenshot", o.screenshot, "With --window: where F12 writes what is shown (.png)");
}

} // namespace texview
