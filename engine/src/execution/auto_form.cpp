#include "texgraph/gpu/auto_form.hpp"

#include "texgraph/atomic_file.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/gpu_timer.hpp"
#include "texgraph/technique_json.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

namespace texgraph {
namespace {

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

double measure(const Context& context, TechniqueRenderer& renderer, const Plan& plan,
               const Technique& technique, std::span<const TechniqueDraw> draws, const TechniqueFrame& frame,
               const RenderTarget& target, const AutoFormRequest& request) {
    std::vector<double> frames;
    GpuTimer timer(context, static_cast<std::uint32_t>(plan.passes.size()));
    for (int i = 0; i <= request.frames; ++i) {
        renderer.render(plan, technique, draws, frame, target, &timer, request.baseDir);
        double total = 0.0;
        for (const auto& scope : timer.results())
            total += scope.milliseconds;
        if (i > 0) frames.push_back(total); // the first frame compiles and uploads
    }
    return median(frames);
}

std::string cacheKey(const Context& context, const Technique& technique, const RenderTarget& target,
                     const AutoFormRequest& request) {
    const auto& caps = context.capabilities();
    const std::string text = serializeTechnique(technique) + "|" + caps.deviceName + "|" + caps.driverInfo +
                             "|" + std::to_string(target.desc().width) + "x" +
                             std::to_string(target.desc().height) + "|" +
                             std::string(intermediateName(request.intermediate));
    return std::to_string(std::hash<std::string>{}(text));
}

nlohmann::json readCache(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) return nlohmann::json::object();
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
        return nlohmann::json::object(); // a damaged cache is only a lost measurement
    }
}

} // namespace

AutoFormChoice chooseFormByMeasurement(const Context& context, TechniqueRenderer& renderer,
                                       const Technique& technique, std::span<const TechniqueDraw> draws,
                                       const TechniqueFrame& frame, const RenderTarget& target,
                                       const AutoFormRequest& request) {
    const std::string key = cacheKey(context, technique, target, request);
    if (!request.cacheFile.empty()) {
        const auto cache = readCache(request.cacheFile);
        if (cache.contains(key)) {
            const auto& entry = cache.at(key);
            return AutoFormChoice{.form = entry.value("form", "multitexture") == "multipass"
                                              ? Form::MultiPass
                                              : Form::MultiTexture,
                                  .multiTextureMs = entry.value("multitexture_ms", 0.0),
                                  .multiPassMs = entry.value("multipass_ms", 0.0),
                                  .fromCache = true,
                                  .why = entry.value("why", "") + " (remembered)"};
        }
    }
    AutoFormChoice choice;
    const CompileOptions base{.intermediate = request.intermediate};
    const Plan fused = compile(technique, {.form = Form::MultiTexture, .intermediate = request.intermediate},
                               context.capabilities());
    choice.multiTextureMs = measure(context, renderer, fused, technique, draws, frame, target, request);
    const double bound = multiPassErrorBound255(technique, request.intermediate);
    if (bound > request.maxError255) {
        choice.why = "multi-pass through " + std::string(intermediateName(request.intermediate)) +
                     " may add " + std::to_string(bound) + "/255, more than the " +
                     std::to_string(request.maxError255) + "/255 asked: multi-texture";
    } else {
        const Plan passes = compile(technique, {.form = Form::MultiPass, .intermediate = base.intermediate},
                                    context.capabilities());
        choice.multiPassMs = measure(context, renderer, passes, technique, draws, frame, target, request);
        choice.form = choice.multiPassMs < choice.multiTextureMs ? Form::MultiPass : Form::MultiTexture;
        choice.why = "measured " + std::to_string(choice.multiTextureMs) + " ms multi-texture, " +
                     std::to_string(choice.multiPassMs) + " ms multi-pass (median of " +
                     std::to_string(request.frames) + " frames)";
    }
    if (!request.cacheFile.empty()) {
        auto cache = readCache(request.cacheFile);
        cache[key] = {{"form", std::string(formName(choice.form))},
                      {"multitexture_ms", choice.multiTextureMs},
                      {"multipass_ms", choice.multiPassMs},
                      {"why", choice.why}};
        const std::string text = cache.dump(2);
        writeFileAtomically(request.cacheFile, std::as_bytes(std::span(text)));
    }
    return choice;
}

} // namespace texgraph
