// A plan as stable text (one line per fact, so a golden diff shows exactly what changed) and as Graphviz.
#include "texgraph/plan.hpp"
#include "texgraph/technique_names.hpp"
#include "util/enum_names.hpp"

#include <sstream>

namespace texgraph {
namespace {

constexpr EnumName<Form> kFormNames[] = {
    {Form::MultiTexture, "multitexture"}, {Form::MultiPass, "multipass"}, {Form::Auto, "auto"}};
constexpr EnumName<IntermediatePrecision> kIntermediateNames[] = {
    {IntermediatePrecision::Rgba8, "rgba8"},
    {IntermediatePrecision::Rgba16F, "rgba16f"},
    {IntermediatePrecision::Rgba32F, "rgba32f"}};

std::string_view opName(BlendOp op) {
    switch (op) {
    case BlendOp::Add:
        return "ADD";
    case BlendOp::Subtract:
        return "SUBTRACT";
    case BlendOp::ReverseSubtract:
        return "REVERSE_SUBTRACT";
    }
    return "?";
}

// The target as a pass's arrow points at it (and as Graphviz names its node).
std::string targetText(const PlanTarget& target) {
    switch (target.kind) {
    case PlanTarget::Kind::Output:
    case PlanTarget::Kind::Accumulation:
    case PlanTarget::Kind::Scratch:
        return std::string(targetName(target));
    case PlanTarget::Kind::PassResult:
        return "pass:" + target.pass;
    case PlanTarget::Kind::CubeMap:
        return "cube:" + target.pass + " (6 faces)";
    }
    return "?";
}

std::string blendText(const PassBlend& blend) {
    if (!blend.enable) return "off";
    std::string text =
        "rgb " + std::string(blendFactorName(blend.srcColor)) + " " + std::string(opName(blend.colorOp)) +
        " " + std::string(blendFactorName(blend.dstColor)) + ", alpha " +
        std::string(blendFactorName(blend.srcAlpha)) + " " + std::string(opName(blend.alphaOp)) + " " +
        std::string(blendFactorName(blend.dstAlpha));
    if (blend.usesConstant)
        text += blend.constantStage < 0 ? ", the technique's blend constant"
                                        : ", constant from stage " + std::to_string(blend.constantStage);
    return text;
}

std::string programText(const PassProgram& program) {
    std::string text = program.chain;
    if (program.readsAccumulationOnly) return text + " result";
    text += " stages";
    for (int stage : program.stages)
        text += " " + std::to_string(stage);
    if (program.start == PassProgram::Start::ReadAccumulation) text += ", PREVIOUS from the accumulation";
    if (program.writesBlendSource) text += ", writes the blend source";
    if (program.fusesExtraPasses) text += ", extra passes inline";
    for (const auto& framebufferPass : program.framebufferPasses)
        text += ", then FRAMEBUFFER pass " + framebufferPass + " blended in";
    return text;
}

} // namespace

std::string_view targetName(const PlanTarget& target) {
    switch (target.kind) {
    case PlanTarget::Kind::Output:
        return "output";
    case PlanTarget::Kind::Accumulation:
        return "accumulation";
    case PlanTarget::Kind::Scratch:
        return "scratch";
    case PlanTarget::Kind::PassResult:
    case PlanTarget::Kind::CubeMap:
        return target.pass;
    }
    return "?";
}

std::optional<TargetId> Plan::findTarget(PlanTarget::Kind kind, std::string_view pass) const {
    for (std::size_t i = 0; i < targets.size(); ++i)
        if (targets[i].kind == kind && targets[i].pass == pass) return static_cast<TargetId>(i);
    return std::nullopt;
}

std::string_view formName(Form form) {
    return nameOf(kFormNames, form);
}
std::optional<Form> formFromName(std::string_view name) {
    return valueOf(kFormNames, name);
}
std::string_view intermediateName(IntermediatePrecision precision) {
    return nameOf(kIntermediateNames, precision);
}
std::optional<IntermediatePrecision> intermediateFromName(std::string_view name) {
    return valueOf(kIntermediateNames, name);
}

std::string Plan::text() const {
    std::ostringstream out;
    out << "plan \"" << technique << "\": " << formName(form) << " (requested " << formName(requested)
        << "), intermediate " << intermediateName(intermediate) << ", " << passes.size() << " pass"
        << (passes.size() == 1 ? "" : "es") << "\n";
    for (const auto& note : notes)
        out << "note: " << note << "\n";
    for (std::size_t i = 0; i < passes.size(); ++i) {
        const auto& pass = passes[i];
        out << "pass " << i << " \"" << pass.name << "\" -> " << targetText(targetOf(pass))
            << (pass.clear ? " (cleared)" : "") << "\n";
        out << "  computes: " << programText(pass.program)
            << (pass.program.alphaTestsWholeChain ? ", alpha test by the whole chain's alpha"
                : pass.program.alphaTest          ? ", alpha test"
                                                  : "")
            << "\n";
        if (pass.alphaToCoverage) out << "  coverage: alpha to coverage (alpha masks the output's samples)\n";
        out << "  blend: " << blendText(pass.blend) << "\n";
        out << "  depth: "
            << (pass.depth.test ? std::string(compareFunctionName(pass.depth.function)) : "off")
            << (pass.depth.write ? ", writes" : ", no writes") << "\n";
        if (!pass.reads.empty()) {
            out << "  reads:";
            for (const TargetId read : pass.reads)
                out << " " << targetName(targets.at(read));
            out << "\n";
        }
        if (pass.copyScratchTo)
            out << "  then: copy scratch to " << targetName(targets.at(*pass.copyScratchTo)) << "\n";
        out << "  why: " << pass.why << "\n";
    }
    return out.str();
}

std::string Plan::dot() const {
    std::ostringstream out;
    out << "digraph plan {\n  rankdir=LR;\n  label=\"" << technique << " (" << formName(form) << ", "
        << intermediateName(intermediate) << ")\";\n  node [shape=box, fontname=\"monospace\"];\n";
    for (std::size_t i = 0; i < passes.size(); ++i) {
        const auto& pass = passes[i];
        out << "  p" << i << " [label=\"" << pass.name << "\\n"
            << programText(pass.program) << (pass.alphaToCoverage ? ", alpha to coverage" : "") << "\\nblend "
            << blendText(pass.blend) << "\"];\n";
        const std::string target = targetText(targetOf(pass));
        out << "  \"" << target << "\" [shape=ellipse];\n  p" << i << " -> \"" << target << "\";\n";
        for (const TargetId read : pass.reads)
            out << "  \"" << targetText(targets.at(read)) << "\" -> p" << i << " [style=dashed];\n";
        if (pass.copyScratchTo)
            out << "  \"scratch\" -> \"" << targetText(targets.at(*pass.copyScratchTo)) << "\" [label=\"copy\"];\n";
        if (i > 0) out << "  p" << i - 1 << " -> p" << i << " [style=dotted, arrowhead=none];\n";
    }
    out << "}\n";
    return out.str();
}

} // namespace texgraph
