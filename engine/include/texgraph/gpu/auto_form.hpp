// Form::Auto: which of MULTITEXTURE and MULTIPASS is faster for a technique on this device, measured (a few
// frames of each, GPU timestamps) among the forms whose error bound meets the accuracy asked, and remembered
// in a cache file so the measurement runs once per technique, device and size.
#pragma once

#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/plan.hpp"

#include <filesystem>
#include <span>
#include <string>

namespace texgraph {

struct AutoFormRequest {
    IntermediatePrecision intermediate = IntermediatePrecision::Rgba16F;
    double maxError255 = 1.0;        // the accuracy asked, in 1/255 of full scale
    int frames = 5;                  // measured per form, after one warm-up frame
    std::filesystem::path cacheFile; // empty: measure every time
    std::filesystem::path baseDir;   // for the technique's file textures
};

struct AutoFormChoice {
    Form form = Form::MultiTexture;
    double multiTextureMs = 0.0; // median GPU time of a frame
    double multiPassMs = 0.0;    // 0 when not eligible
    bool fromCache = false;
    std::string why;
};

AutoFormChoice chooseFormByMeasurement(const Context& context, TechniqueRenderer& renderer,
                                       const Technique& technique, std::span<const TechniqueDraw> draws,
                                       const TechniqueFrame& frame, const RenderTarget& target,
                                       const AutoFormRequest& request);

} // namespace texgraph
