// texgraph-view's command line: the options, their checks (usage errors exit 2 before anything runs), and the
// environment they name.
#pragma once

#include "environment_option.hpp"
#include "texgraph/environment_map.hpp"
#include "texgraph/technique.hpp"
#include "texgraph/view_scene.hpp"

#include <CLI/CLI.hpp>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace texview {

struct Options {
    std::string scenePath, out, size = "1024x768", orbit, env = "procedural", shading = "pbr",
                                debugView = "none";
    std::vector<std::string> techniques; // --technique MATERIAL=FILE or MATERIAL+=FILE
    std::string screenshot, form = "multitexture", intermediate = "rgba16f", lightmap = "on";
    std::string animation = "all"; // all, none, or an index
    std::string variant;           // KHR_materials_variants: a variant's name or index
    std::string punctualLights = "on";
    std::string toneMapper = "neutral"; // as the glTF Sample Viewer's default
    std::string panel = "on";           // the window's on-screen panel
    std::string background; // env, blur or R,G,B; empty: env where --env names one, else the clear colour
    float time = -1.0f;     // seconds into the animations; negative: the rest pose
    int cameraIndex = -1, envSize = 128;
    int msaa = 1; // samples per pixel of the picture (1 or 4), resolved before it is written or shown
    float exposure = 1.0f, progressAfter = 1.0f;
    float envRotation = 0.0f, envIntensity = 1.0f; // degrees about glTF's up; a scale of its light
    bool explain = false, window = false, report = false;
};

void addOptions(CLI::App& app, Options& o);

// The animation index (texgraph::kAllAnimations, kNoAnimation or 0, 1, ...) of --animation's text; throws
// texgraph::Error naming the scene when it has no such animation.
int animationOf(const std::string& text, const texgraph::ViewScene& scene);

// --background's R,G,B (linear, each in [0, 1]); nothing for env, blur or anything else.
std::optional<std::array<float, 3>> parseBackgroundColor(const std::string& text);

// YAW,PITCH,DIST; nothing when the text is not that.
std::optional<std::array<float, 3>> parseOrbit(const std::string& text);

// The environment a scene is lit by: the closed-form sky, a folder of cube faces, or an image file (2:1
// equirectangular, else a 4:3 horizontal cross), as a cube of `size`: as a technique's texture source
// (classic shading reflects it) and its images.
using texgraph::program::environmentSource;
using texgraph::program::loadEnvironment;

} // namespace texview
