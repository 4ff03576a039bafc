// Can a stage be computed by blend state against the framebuffer (which holds PREVIOUS)? If so, with which
// factors and what must the pass's shader write; if not, why. Reads only the combine table.
#pragma once

#include "texgraph/plan.hpp"
#include "texgraph/technique.hpp"

#include <optional>
#include <string>

namespace texgraph {

// What the blended pass's fragment shader writes in one channel.
struct BlendOutput {
    enum class Kind { WholeResult, Argument, Nothing } kind = Kind::WholeResult;
    int argument = -1;       // Kind::Argument: this argument, with its operand applied
    int weightArgument = -1; // RGB only: written to the source alpha (INTERPOLATE's weight)
};

struct StageBlend {
    PassBlend blend;
    BlendOutput rgb;
    BlendOutput alpha;
};

struct BlendLowering {
    std::optional<StageBlend> stage; // set: expressible
    std::string why;                 // how it is expressed, or why it is not
};

// `clampingTarget`: the accumulation target is UNORM (blending clamps to [0,1] as the stage would). With
// UNBOUNDED values a colour result may leave [0, 1] on a float target: that is what the stage computes.
BlendLowering lowerStageToBlend(const Combine& combine, int stageIndex, bool clampingTarget,
                                ValueRange range = ValueRange::Unit);

} // namespace texgraph
