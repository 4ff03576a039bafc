#include "lowering/blend_lowering.hpp"

#include "texgraph/combine_table.hpp"
#include "texgraph/technique_names.hpp"

namespace texgraph {
namespace {

// For the alpha channel, blend factors that read colour read alpha instead.
BlendFactor forAlpha(BlendFactor factor) {
    switch (factor) {
    case BlendFactor::SrcColor:
        return BlendFactor::SrcAlpha;
    case BlendFactor::OneMinusSrcColor:
        return BlendFactor::OneMinusSrcAlpha;
    case BlendFactor::DstColor:
        return BlendFactor::DstAlpha;
    case BlendFactor::OneMinusDstColor:
        return BlendFactor::OneMinusDstAlpha;
    default:
        return factor;
    }
}

bool isPlainPrevious(const CombineChannel& channel, int argument, bool alphaChannel) {
    const auto index = static_cast<std::size_t>(argument);
    return channel.sources[index].kind == SourceKind::Previous &&
           channel.operands[index] == (alphaChannel ? Operand::SrcAlpha : Operand::SrcColor);
}

struct ChannelLowering {
    bool ok = false;
    BlendFactor src = BlendFactor::One, dst = BlendFactor::Zero;
    BlendOp op = BlendOp::Add;
    BlendOutput output;
    bool usesConstant = false;
    std::string why;
};

ChannelLowering failure(std::string why) {
    ChannelLowering lowering;
    lowering.why = std::move(why);
    return lowering;
}

ChannelLowering lowerChannel(const CombineChannel& channel, bool alphaChannel, bool clampingTarget,
                             ValueRange range) {
    const auto& info = combineFunctionInfo(channel.function);
    const std::string what =
        std::string(alphaChannel ? "alpha " : "rgb ") + std::string(combineFunctionName(channel.function));
    int previousReads = 0;
    for (int a = 0; a < info.arguments; ++a)
        if (channel.sources[static_cast<std::size_t>(a)].kind == SourceKind::Previous) ++previousReads;
    if (channel.function == CombineFunction::Dot3Rgba)
        return failure("DOT3_RGBA writes its colour result to alpha: blending cannot route colour to alpha");
    if (previousReads == 0) {
        // The pass computes the whole result and replaces what is there.
        ChannelLowering whole = failure(what + " does not read PREVIOUS: written whole (ONE, ZERO)");
        whole.ok = true; // output defaults to the whole result with factors (ONE, ZERO)
        return whole;
    }
    if (previousReads > 1) return failure(what + " reads PREVIOUS twice: blending sees it once");
    for (int p = 0; p < info.blendPatternCount; ++p) {
        const auto& pattern = info.blendPatterns[static_cast<std::size_t>(p)];
        if (!isPlainPrevious(channel, pattern.previousArgument, alphaChannel)) continue;
        if (pattern.scale != channel.scale) continue;
        // A weight goes through the source alpha: the alpha channel cannot also carry its own output there,
        // and for colour the weight must be one number (an alpha operand).
        if (pattern.weightArgument >= 0 && alphaChannel) continue;
        if (pattern.weightArgument >= 0) {
            const Operand weight = channel.operands[static_cast<std::size_t>(pattern.weightArgument)];
            if (weight != Operand::SrcAlpha && weight != Operand::OneMinusSrcAlpha) continue;
        }
        if (pattern.constantArgument >= 0 &&
            channel.sources[static_cast<std::size_t>(pattern.constantArgument)].kind != SourceKind::Constant)
            continue;
        const bool keptInUnitRange = alphaChannel || range == ValueRange::Unit;
        if (!pattern.staysInUnitRange && !clampingTarget && keptInUnitRange)
            return failure(what +
                           " can leave [0,1] and a float accumulation target does not clamp after blending");
        ChannelLowering lowering;
        lowering.ok = true;
        lowering.src = alphaChannel ? forAlpha(pattern.src) : pattern.src;
        lowering.dst = alphaChannel ? forAlpha(pattern.dst) : pattern.dst;
        lowering.op = pattern.op;
        lowering.usesConstant = pattern.constantArgument >= 0;
        const bool keepsFramebuffer = pattern.src == BlendFactor::Zero && pattern.dst == BlendFactor::One;
        lowering.output.kind = keepsFramebuffer ? BlendOutput::Kind::Nothing : BlendOutput::Kind::Argument;
        if (!keepsFramebuffer) {
            lowering.output.argument = pattern.outputArgument;
            lowering.output.weightArgument = pattern.weightArgument;
        }
        lowering.why = what + " as " + std::string(blendFactorName(lowering.src)) + " * source + " +
                       std::string(blendFactorName(lowering.dst)) + " * framebuffer";
        return lowering;
    }
    return failure(what + " with PREVIOUS as an argument (scale " + std::to_string(channel.scale) +
                   ") has no blend-state form");
}

} // namespace

BlendLowering lowerStageToBlend(const Combine& combine, int stageIndex, bool clampingTarget,
                                ValueRange range) {
    const std::string stage = "stage " + std::to_string(stageIndex) + ": ";
    const auto rgb = lowerChannel(combine.rgb, false, clampingTarget, range);
    if (!rgb.ok) return {std::nullopt, stage + rgb.why};
    // DOT3_RGBA's alpha function is ignored; its rgb already failed above.
    const auto alpha = lowerChannel(combine.alpha, true, clampingTarget, range);
    if (!alpha.ok) return {std::nullopt, stage + alpha.why};
    if (rgb.output.weightArgument >= 0 && alpha.output.kind != BlendOutput::Kind::Nothing)
        return {std::nullopt, stage +
                                  "the source alpha would have to carry both the colour weight and the alpha "
                                  "result"};
    StageBlend result;
    result.rgb = rgb.output;
    result.alpha = alpha.output;
    result.blend = PassBlend{.enable = true,
                             .srcColor = rgb.src,
                             .dstColor = rgb.dst,
                             .colorOp = rgb.op,
                             .srcAlpha = alpha.src,
                             .dstAlpha = alpha.dst,
                             .alphaOp = alpha.op,
                             .usesConstant = rgb.usesConstant || alpha.usesConstant,
                             .constantStage = (rgb.usesConstant || alpha.usesConstant) ? stageIndex : -1};
    return {result, stage + rgb.why + "; " + alpha.why};
}

} // namespace texgraph
