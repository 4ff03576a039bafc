#include "texgraph/combine_table.hpp"
#include "texgraph/plan.hpp"
#include "texgraph/technique.hpp"

#include <algorithm>
#include <cstddef>

namespace texgraph {
namespace {

// How much a stage can amplify an error already in PREVIOUS: every argument that reads it moves the result
// by the function's argument gain, times the channel's scale (the larger of colour and alpha; DOT3_RGBA's
// alpha is its dot product at ALPHA_SCALE).
double previousGain(const Stage& stage, int stageIndex) {
    const Combine combine = effectiveCombine(stage, stageIndex);
    double gain = 0.0;
    for (const auto* channel : {&combine.rgb, &combine.alpha}) {
        const auto& info = combineFunctionInfo(channel->function);
        double reads = 0.0;
        for (int a = 0; a < info.arguments; ++a)
            if (channel->sources[static_cast<std::size_t>(a)].kind == SourceKind::Previous) reads += 1.0;
        gain = std::max(gain, reads * info.argumentGain * channel->scale);
    }
    if (combine.rgb.function == CombineFunction::Dot3Rgba) {
        double reads = 0.0;
        for (int a = 0; a < 2; ++a)
            if (combine.rgb.sources[static_cast<std::size_t>(a)].kind == SourceKind::Previous) reads += 1.0;
        gain = std::max(gain, reads * combineFunctionInfo(CombineFunction::Dot3Rgba).argumentGain *
                                  combine.alpha.scale);
    }
    return gain;
}

} // namespace

double multiPassErrorBound255(const Technique& technique, IntermediatePrecision intermediate) {
    // Each stored stage rounds by at most half a step of the intermediate; the stages after it carry that
    // error on, amplified by what they do to PREVIOUS.
    const double step = intermediate == IntermediatePrecision::Rgba8     ? 0.5
                        : intermediate == IntermediatePrecision::Rgba16F ? 255.0 * 0.5 / 2048.0 // 11 bits
                                                                         : 255.0 * 0.5 / 16777216.0;
    double bound = 0.0;
    for (std::size_t i = 0; i < technique.stages.size(); ++i)
        bound = (i == 0 ? 0.0 : bound * previousGain(technique.stages[i], static_cast<int>(i))) + step;
    return bound;
}

} // namespace texgraph
