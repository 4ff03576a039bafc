// The combine chain in double precision. Every formula comes from combine_table.hpp (functions, operands and
// env-mode equivalents); this file only routes sources to arguments, scales, clamps and quantizes.
#include "reference/reference_technique.hpp"
#include "texgraph/combine_table.hpp"
#include "texgraph/error.hpp"
#include "texgraph/technique_names.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace texgraph {
namespace {

// What one stage's arguments can read.
struct StageInputs {
    int stageIndex;
    const Stage& stage;
    std::span<const glm::dvec4> textureValues;
    glm::dvec4 primaryColor;
    glm::dvec4 previous;
    const ImageLightingLookup* lighting;
    ValueRange range;
};

std::string stageName(int stageIndex) {
    return "stages[" + std::to_string(stageIndex) + "]";
}

glm::dvec4 textureValue(const StageInputs& in, int unit) {
    if (unit < 0 || static_cast<std::size_t>(unit) >= in.textureValues.size())
        throw Error(stageName(in.stageIndex) + ": a combine argument reads the texture of unit " +
                    std::to_string(unit) + ", but only " + std::to_string(in.textureValues.size()) +
                    " texture values are given");
    return in.textureValues[static_cast<std::size_t>(unit)];
}

glm::dvec4 sourceValue(const CombineSource& source, const StageInputs& in) {
    switch (source.kind) {
    case SourceKind::Texture:
        return textureValue(in, in.stageIndex);
    case SourceKind::TextureUnit:
        return textureValue(in, source.unit);
    case SourceKind::Constant:
        return glm::dvec4(in.stage.constant);
    case SourceKind::PrimaryColor:
        return in.primaryColor;
    case SourceKind::Previous:
        return in.previous;
    }
    throw Error(stageName(in.stageIndex) + ": unknown combine source");
}

// One of COMBINE_RGB / COMBINE_ALPHA: operands on the arguments the function reads, the function, the scale
// and the clamp. An alpha channel's values travel in every component of a dvec3 (applyOperand's convention).
glm::dvec3 evaluateChannel(const CombineChannel& channel, const StageInputs& in, bool alphaChannel) {
    const CombineFunctionInfo& info = combineFunctionInfo(channel.function);
    if (alphaChannel && info.rgbOnly)
        throw Error(stageName(in.stageIndex) + ": " + std::string(combineFunctionName(channel.function)) +
                    " is not an alpha combine function");
    if (channel.scale != 1 && channel.scale != 2 && channel.scale != 4)
        throw Error(stageName(in.stageIndex) + ": " + (alphaChannel ? "ALPHA_SCALE " : "RGB_SCALE ") +
                    std::to_string(channel.scale) + " is not 1, 2 or 4");
    std::array<glm::dvec3, 3> arguments{};
    for (std::size_t k = 0; k < static_cast<std::size_t>(info.arguments); ++k)
        arguments[k] = applyOperand(channel.operands[k], sourceValue(channel.sources[k], in), alphaChannel);
    glm::dvec3 value;
    if (info.readsImageLighting) {
        if (!in.lighting)
            throw Error(stageName(in.stageIndex) + ": " + std::string(combineFunctionName(channel.function)) +
                        " reads the frame's image lighting, and none is given");
        value = info.evaluateLit(arguments[0], arguments[1], arguments[2], *in.lighting);
    } else {
        value = info.evaluate(arguments[0], arguments[1], arguments[2]);
    }
    const glm::dvec3 scaled = value * static_cast<double>(channel.scale);
    // A DOT3 result is a cosine, kept in [0, 1] in either range (as the generated shaders keep it).
    if (!alphaChannel && !info.rgbOnly && in.range == ValueRange::Unbounded) return glm::max(scaled, 0.0);
    return glm::clamp(scaled, 0.0, 1.0);
}

glm::dvec4 evaluateStage(const StageInputs& in) {
    const Combine combine = effectiveCombine(in.stage, in.stageIndex);
    const glm::dvec3 rgb = evaluateChannel(combine.rgb, in, false);
    // DOT3_RGBA writes its dot product to alpha as well, and the alpha function is ignored; but alpha is
    // still scaled by ALPHA_SCALE (ARB_texture_env_dot3: "the result is multiplied by RGB_SCALE and
    // ALPHA_SCALE" applies to the alpha it places), so it is the RGB channel evaluated at the alpha scale.
    if (combine.rgb.function == CombineFunction::Dot3Rgba) {
        CombineChannel dotAtAlphaScale = combine.rgb;
        dotAtAlphaScale.scale = combine.alpha.scale;
        return {rgb, evaluateChannel(dotAtAlphaScale, in, false).r};
    }
    return {rgb, evaluateChannel(combine.alpha, in, true).x};
}

// A framebuffer of `bits` per channel stores round(v * (2^bits - 1)) / (2^bits - 1).
glm::dvec4 quantize(const glm::dvec4& value, int bits) {
    const double steps = std::ldexp(1.0, bits) - 1.0;
    return glm::round(value * steps) / steps;
}

} // namespace

glm::dvec4 referenceCombineChain(const std::vector<Stage>& stages, std::span<const glm::dvec4> textureValues,
                                 const glm::dvec4& primaryColor, std::optional<int> quantizeBits,
                                 const ImageLightingLookup* lighting, ValueRange range) {
    if (quantizeBits && (*quantizeBits < 1 || *quantizeBits > 32))
        throw Error("referenceCombineChain: cannot quantize to " + std::to_string(*quantizeBits) + " bits");
    glm::dvec4 previous = primaryColor; // stage 0's PREVIOUS is the fragment's primary colour
    for (std::size_t i = 0; i < stages.size(); ++i) {
        const StageInputs inputs{
            static_cast<int>(i), stages[i], textureValues, primaryColor, previous, lighting, range};
        previous = evaluateStage(inputs);
        if (quantizeBits) previous = quantize(previous, *quantizeBits);
    }
    return previous;
}

} // namespace texgraph
