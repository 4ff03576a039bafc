// compile(): a technique to passes. The steps, in order:
//  1. check what the description refers to (stages, units, extra passes) and that every combine is defined;
//  2. MULTITEXTURE: fuse every stage (extra passes inline) into one shader, splitting into runs of passes
//     only when the samplers exceed the device's limit;
//  3. MULTIPASS: one pass per stage into an accumulation target, each blended into the framebuffer when the
//     combine table has a blend form for it, else computed through a scratch target that reads the
//     accumulation; extra passes first, into targets of their own; a final pass presents the result with the
//     technique's alpha test, blending and depth state.
#include "lowering/blend_lowering.hpp"
#include "texgraph/combine_table.hpp"
#include "texgraph/device_capabilities.hpp"
#include "texgraph/error.hpp"
#include "texgraph/plan.hpp"
#include "texgraph/technique_names.hpp"
#include "util/json_path.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

namespace texgraph {
namespace {

const ExtraPass* findPass(const Technique& technique, const std::string& name) {
    for (const auto& pass : technique.passes)
        if (pass.name == name) return &pass;
    return nullptr;
}

void checkChain(const Technique& technique, const std::vector<Stage>& stages, const std::string& chain) {
    if (stages.empty()) throw Error(chain + ": a technique needs at least one stage");
    for (int i = 0; i < static_cast<int>(stages.size()); ++i) {
        const auto& stage = stages[static_cast<std::size_t>(i)];
        const std::string where = chain + " stages[" + std::to_string(i) + "]";
        if (stage.texture.kind == TextureSource::Kind::Pass && !findPass(technique, stage.texture.pass))
            throw Error(where + ": reads pass \"" + stage.texture.pass +
                        "\", which the technique does not have");
        if (stage.texture.kind == TextureSource::Kind::Pass &&
            findPass(technique, stage.texture.pass)->target == PassTarget::Framebuffer)
            throw Error(where + ": reads pass \"" + stage.texture.pass +
                        "\", a FRAMEBUFFER pass, which draws into the output and has no result to read");
        const Combine combine = effectiveCombine(stage, i);
        for (const auto* channel : {&combine.rgb, &combine.alpha})
            for (const auto& source : channel->sources)
                if (source.kind == SourceKind::TextureUnit &&
                    (source.unit < 0 || source.unit >= static_cast<int>(stages.size())))
                    throw Error(where + ": TEXTURE" + std::to_string(source.unit) + " is beyond the " +
                                std::to_string(stages.size()) + " stages of the chain");
    }
}

// Extra passes in an order where every pass comes after the passes it reads; a cycle is an error.
std::vector<const ExtraPass*> orderExtraPasses(const Technique& technique) {
    std::vector<const ExtraPass*> order;
    std::map<std::string, int> state; // 1: visiting, 2: done
    std::function<void(const ExtraPass&, std::vector<std::string>&)> visit =
        [&](const ExtraPass& pass, std::vector<std::string>& path) {
            if (state[pass.name] == 2) return;
            path.push_back(pass.name);
            if (state[pass.name] == 1) {
                std::string cycle;
                for (const auto& name : path)
                    cycle += (cycle.empty() ? "" : " -> ") + name;
                throw Error("passes: cycle " + cycle);
            }
            state[pass.name] = 1;
            for (const auto& stage : pass.stages)
                if (stage.texture.kind == TextureSource::Kind::Pass) {
                    const auto* read = findPass(technique, stage.texture.pass);
                    if (!read)
                        throw Error("passes[" + pass.name + "]: reads unknown pass \"" + stage.texture.pass +
                                    "\"");
                    visit(*read, path);
                }
            state[pass.name] = 2;
            path.pop_back();
            order.push_back(&pass);
        };
    for (const auto& pass : technique.passes) {
        std::vector<std::string> path;
        visit(pass, path);
    }
    return order;
}

bool readsCube(const Technique& technique, const Stage& stage) {
    if (stage.texture.kind != TextureSource::Kind::Pass) return false;
    const auto* pass = findPass(technique, stage.texture.pass);
    return pass && pass->target == PassTarget::CubeMap;
}

// The plan's target of `target`'s kind and pass, added if it has none yet.
TargetId addTarget(Plan& plan, PlanTarget target) {
    if (auto found = plan.findTarget(target.kind, target.pass)) return *found;
    plan.targets.push_back(std::move(target));
    return static_cast<TargetId>(plan.targets.size() - 1);
}

TargetId accumulationTarget(Plan& plan) {
    return addTarget(plan, PlanTarget{.kind = PlanTarget::Kind::Accumulation});
}

TargetId scratchTarget(Plan& plan) {
    const TargetId depth = accumulationTarget(plan);
    return addTarget(plan, PlanTarget{.kind = PlanTarget::Kind::Scratch, .depthFrom = depth});
}

// The target that holds extra pass `name`'s result: a cube map, or a same-fragment pass's own target.
TargetId passResultTarget(const Technique& technique, Plan& plan, const std::string& name) {
    const ExtraPass* extra = findPass(technique, name);
    if (extra->target == PassTarget::CubeMap)
        return addTarget(plan,
                         PlanTarget{.kind = PlanTarget::Kind::CubeMap, .pass = name, .cubeSize = extra->cube.size});
    const TargetId depth = accumulationTarget(plan);
    return addTarget(plan, PlanTarget{.kind = PlanTarget::Kind::PassResult, .pass = name, .depthFrom = depth});
}

void addRead(std::vector<TargetId>& reads, TargetId target) {
    if (std::find(reads.begin(), reads.end(), target) == reads.end()) reads.push_back(target);
}

// Samplers a fused evaluation of `stages` binds: one per texture (a cube map is one), same-fragment extra
// passes' stages counted inline.
int fusedSamplerCount(const Technique& technique, const std::vector<Stage>& stages,
                      std::set<std::string>& seen) {
    int count = 0;
    for (const auto& stage : stages) {
        if (stage.texture.kind != TextureSource::Kind::Pass || readsCube(technique, stage)) {
            ++count;
            continue;
        }
        if (!seen.insert(stage.texture.pass).second) continue;
        count += fusedSamplerCount(technique, findPass(technique, stage.texture.pass)->stages, seen);
    }
    return count;
}

// The cube maps a fused evaluation of `stages` samples, through the same-fragment passes it inlines.
void fusedCubeReads(const Technique& technique, const std::vector<Stage>& stages, Plan& plan,
                    std::vector<TargetId>& reads) {
    for (const auto& stage : stages) {
        if (stage.texture.kind != TextureSource::Kind::Pass) continue;
        if (readsCube(technique, stage))
            addRead(reads, passResultTarget(technique, plan, stage.texture.pass));
        else
            fusedCubeReads(technique, findPass(technique, stage.texture.pass)->stages, plan, reads);
    }
}

bool inlinesSameFragmentPasses(const Technique& technique, const std::vector<Stage>& stages) {
    return std::any_of(stages.begin(), stages.end(), [&](const Stage& stage) {
        return stage.texture.kind == TextureSource::Kind::Pass && !readsCube(technique, stage);
    });
}

bool hasSameFragmentPasses(const Technique& technique) {
    return std::any_of(technique.passes.begin(), technique.passes.end(),
                       [](const ExtraPass& pass) { return pass.target == PassTarget::SameFragment; });
}

// A cube-map pass: its chain fused into one shader, drawn once per face. It is never split per stage or
// inlined into its readers, in either form: its result is sampled by direction, not at the reader's fragment.
void lowerCubePass(const Technique& technique, const ExtraPass& extra, int limit, Plan& plan) {
    std::set<std::string> seen;
    const int samplers = fusedSamplerCount(technique, extra.stages, seen);
    if (samplers > limit)
        throw Error("pass \"" + extra.name + "\": " + std::to_string(samplers) +
                    " samplers in a cube-map pass exceed the device limit of " + std::to_string(limit));
    PlanPass pass{.name = "cube " + extra.name,
                  .target = passResultTarget(technique, plan, extra.name),
                  .clear = true,
                  .program = {.chain = extra.name,
                              .fusesExtraPasses = inlinesSameFragmentPasses(technique, extra.stages)},
                  .depth = DepthTest{.test = false, .write = false, .function = CompareFunction::Always}};
    for (int i = 0; i < static_cast<int>(extra.stages.size()); ++i)
        pass.program.stages.push_back(i);
    fusedCubeReads(technique, extra.stages, plan, pass.reads);
    const auto& c = extra.cube.center;
    pass.why = "rendered from (" + formatNumber(c.x) + ", " + formatNumber(c.y) + ", " + formatNumber(c.z) +
               ") into the six faces of a " + std::to_string(extra.cube.size) + "x" +
               std::to_string(extra.cube.size) + " " + std::string(intermediateName(plan.intermediate)) +
               " cube map (the intermediate precision) with 90-degree frusta; sampled by direction, so not "
               "fused into its readers";
    plan.passes.push_back(std::move(pass));
}

std::vector<const ExtraPass*> framebufferPasses(const Technique& technique) {
    std::vector<const ExtraPass*> passes;
    for (const auto& pass : technique.passes)
        if (pass.target == PassTarget::Framebuffer) passes.push_back(&pass);
    return passes;
}

// Every extra pass the output depends on, through any reads: of the main chain and the FRAMEBUFFER passes.
std::set<std::string> passesRead(const Technique& technique) {
    std::set<std::string> read;
    std::function<void(const std::vector<Stage>&)> visit = [&](const std::vector<Stage>& stages) {
        for (const auto& stage : stages)
            if (stage.texture.kind == TextureSource::Kind::Pass && read.insert(stage.texture.pass).second)
                visit(findPass(technique, stage.texture.pass)->stages);
    };
    visit(technique.stages);
    for (const auto* pass : framebufferPasses(technique))
        visit(pass->stages);
    return read;
}

void noteUnreadPasses(const Technique& technique, Plan& plan) {
    const auto read = passesRead(technique);
    for (const auto& pass : technique.passes)
        if (!read.count(pass.name) && pass.target != PassTarget::Framebuffer)
            plan.notes.push_back("pass \"" + pass.name +
                                 "\" is read by no stage the output depends on: not rendered");
}

void lowerCubePasses(const Technique& technique, int limit, Plan& plan) {
    const auto read = passesRead(technique);
    for (const auto* extra : orderExtraPasses(technique))
        if (extra->target == PassTarget::CubeMap && read.count(extra->name))
            lowerCubePass(technique, *extra, limit, plan);
}

DepthTest laterPassDepth() {
    // Positions are computed identically in every pass, so EQUAL passes exactly the fragments of the first.
    return DepthTest{.test = true, .write = false, .function = CompareFunction::Equal};
}

// glBlendFunc's one factor pair for colour and alpha; its constant is the Blending's own (the technique's,
// or a FRAMEBUFFER pass's).
PassBlend blendOf(const Blending& blending) {
    if (!blending.enable) return {};
    const auto constant = [](BlendFactor factor) {
        return factor == BlendFactor::ConstantColor || factor == BlendFactor::OneMinusConstantColor;
    };
    return PassBlend{.enable = true,
                     .srcColor = blending.source,
                     .dstColor = blending.destination,
                     .srcAlpha = blending.source,
                     .dstAlpha = blending.destination,
                     .usesConstant = constant(blending.source) || constant(blending.destination),
                     .constantStage = -1};
}

PassBlend techniqueBlend(const Technique& technique) {
    return blendOf(technique.blending);
}

// A FRAMEBUFFER pass as OpenGL draws it: its whole chain over the same geometry into the output, on the
// fragments the technique left there (depth EQUAL), with its own alpha test and blending.
PlanPass framebufferPlanPass(const Technique& technique, const ExtraPass& extra, Plan& plan) {
    PlanPass pass{.name = "framebuffer " + extra.name,
                  .target = kOutputTarget,
                  .program = {.chain = extra.name,
                              .fusesExtraPasses = inlinesSameFragmentPasses(technique, extra.stages),
                              .alphaTest = true},
                  .blend = blendOf(extra.blending),
                  .depth = laterPassDepth()};
    for (int i = 0; i < static_cast<int>(extra.stages.size()); ++i)
        pass.program.stages.push_back(i);
    fusedCubeReads(technique, extra.stages, plan, pass.reads);
    pass.why =
        "FRAMEBUFFER pass: drawn again over the technique's fragments (depth EQUAL) with its own alpha "
        "test and blending";
    return pass;
}

void appendFramebufferPasses(const Technique& technique, Plan& plan) {
    for (const auto* extra : framebufferPasses(technique))
        plan.passes.push_back(framebufferPlanPass(technique, *extra, plan));
}

// Why FRAMEBUFFER passes cannot be folded into the fused shader ("" when they can). Folding blends each
// pass over the fragment's own result instead of over what the target holds, which is the same only when
// the fragment's result is what the target holds: no technique blending, and a depth test that keeps the
// nearest fragment and writes it (so the later passes' EQUAL passes exactly the fragment that stayed).
std::string whyFramebufferPassesStayApart(const Technique& technique) {
    if (technique.blending.enable) return "the technique blends its result into the target";
    const DepthTest& depth = technique.depth;
    if (!depth.test || !depth.write ||
        (depth.function != CompareFunction::Less && depth.function != CompareFunction::LessOrEqual))
        return "the depth state does not keep only the nearest fragment (LESS or LEQUAL with writes)";
    return "";
}

void lowerMultiTexture(const Technique& technique, int limit, Plan& plan) {
    lowerCubePasses(technique, limit, plan);
    std::set<std::string> seen;
    const int samplers = fusedSamplerCount(technique, technique.stages, seen);
    const int stageCount = static_cast<int>(technique.stages.size());
    const auto overlays = framebufferPasses(technique);
    int samplersWithOverlays = samplers;
    for (const auto* overlay : overlays)
        samplersWithOverlays += fusedSamplerCount(technique, overlay->stages, seen);
    std::string apart = whyFramebufferPassesStayApart(technique);
    if (apart.empty() && samplersWithOverlays > limit)
        apart = "folded in, they would need " + std::to_string(samplersWithOverlays) +
                " samplers, more than the device limit of " + std::to_string(limit);
    const bool foldOverlays = !overlays.empty() && apart.empty();
    if (!overlays.empty())
        plan.notes.push_back(foldOverlays
                                 ? "FRAMEBUFFER passes folded into the fused shader: each blended over "
                                   "the fragment's result by its own factors, clamped as a fixed-point "
                                   "framebuffer holds it"
                                 : "FRAMEBUFFER passes drawn as passes of their own: " + apart);
    if (samplers <= limit) {
        PlanPass pass{.name = "fused",
                      .target = kOutputTarget,
                      .clear = false,
                      .program = {.chain = "main",
                                  .fusesExtraPasses = inlinesSameFragmentPasses(technique, technique.stages),
                                  .alphaTest = true},
                      .blend = techniqueBlend(technique),
                      .depth = technique.depth};
        for (int i = 0; i < stageCount; ++i)
            pass.program.stages.push_back(i);
        fusedCubeReads(technique, technique.stages, plan, pass.reads);
        pass.why = "all " + std::to_string(stageCount) + " stages in one fragment shader (" +
                   std::to_string(foldOverlays ? samplersWithOverlays : samplers) +
                   " samplers, device limit " + std::to_string(limit) + ")";
        if (foldOverlays) {
            for (const auto* overlay : overlays) {
                pass.program.framebufferPasses.push_back(overlay->name);
                fusedCubeReads(technique, overlay->stages, plan, pass.reads);
            }
            pass.program.fusesExtraPasses = true; // the FRAMEBUFFER passes' chains are functions too
        }
        plan.passes.push_back(std::move(pass));
        if (!foldOverlays) appendFramebufferPasses(technique, plan);
        return;
    }
    if (hasSameFragmentPasses(technique))
        throw Error("technique \"" + technique.name + "\": more samplers than the device's " +
                    std::to_string(limit) + " with extra passes inlined; use the MULTIPASS form");
    // Runs of stages, each run one pass; a later run reads the accumulation as PREVIOUS (one more sampler).
    const int firstRun = limit;
    const int laterRun = std::max(1, limit - 1);
    plan.notes.push_back(std::to_string(samplers) + " samplers exceed the device limit of " +
                         std::to_string(limit) + ": split into passes of at most " + std::to_string(limit) +
                         " units");
    int next = 0;
    int run = 0;
    while (next < stageCount) {
        const int size = run == 0 ? firstRun : laterRun;
        PlanPass pass{.name = "fused run " + std::to_string(run),
                      .target = run == 0 ? accumulationTarget(plan) : scratchTarget(plan),
                      .clear = run == 0,
                      .program = {.chain = "main",
                                  .start = run == 0 ? PassProgram::Start::Primary
                                                    : PassProgram::Start::ReadAccumulation},
                      .depth = run == 0 ? DepthTest{} : laterPassDepth()};
        for (int i = next; i < std::min(stageCount, next + size); ++i) {
            pass.program.stages.push_back(i);
            const auto& stage = technique.stages[static_cast<std::size_t>(i)];
            if (readsCube(technique, stage)) pass.reads.push_back(passResultTarget(technique, plan, stage.texture.pass));
        }
        if (run > 0) {
            pass.reads.push_back(accumulationTarget(plan)); // last: the shader's PREVIOUS comes from the last read
            pass.copyScratchTo = accumulationTarget(plan);
        }
        pass.why = "stages " + std::to_string(next) + ".." + std::to_string(pass.program.stages.back()) +
                   (run == 0 ? " fused" : " fused, continuing from the accumulation");
        next += size;
        ++run;
        plan.passes.push_back(std::move(pass));
    }
}

bool clamps(IntermediatePrecision precision) {
    return precision == IntermediatePrecision::Rgba8;
}

// `chain`'s stages one pass each into `target` (the accumulation, or a same-fragment pass's result).
void lowerChainMultiPass(const Technique& technique, const std::string& chain, const std::vector<Stage>& stages,
                         TargetId target, IntermediatePrecision precision, Plan& plan) {
    const std::string readsName(targetName(plan.targets.at(target)));
    for (int i = 0; i < static_cast<int>(stages.size()); ++i) {
        const auto& stage = stages[static_cast<std::size_t>(i)];
        PlanPass pass{.name = chain + " stage " + std::to_string(i), .target = target};
        pass.program = {.chain = chain, .stages = {i}};
        if (stage.texture.kind == TextureSource::Kind::Pass)
            pass.reads.push_back(passResultTarget(technique, plan, stage.texture.pass));
        if (i == 0) {
            pass.clear = true;
            pass.depth = DepthTest{};
            pass.why = "stage 0 with the primary colour: nothing in the framebuffer to combine with yet";
            plan.passes.push_back(std::move(pass));
            continue;
        }
        pass.depth = laterPassDepth();
        const auto lowering =
            lowerStageToBlend(effectiveCombine(stage, i), i, clamps(precision), technique.valueRange);
        if (lowering.stage) {
            pass.program.writesBlendSource = true;
            pass.blend = lowering.stage->blend;
            pass.why = lowering.why;
        } else {
            pass.target = scratchTarget(plan);
            pass.program.start = PassProgram::Start::ReadAccumulation;
            pass.reads.push_back(target);
            pass.copyScratchTo = target;
            pass.why =
                lowering.why + ": computed in a scratch target that reads the " + readsName + " as PREVIOUS";
        }
        plan.passes.push_back(std::move(pass));
    }
}

// Same-fragment passes whose targets a multi-pass render needs: those the main chain reads, directly or
// through other same-fragment passes. One read only by cube-map passes is inlined into them instead.
std::set<std::string> sameFragmentTargetsNeeded(const Technique& technique) {
    std::set<std::string> needed;
    std::function<void(const std::vector<Stage>&)> visit = [&](const std::vector<Stage>& stages) {
        for (const auto& stage : stages)
            if (stage.texture.kind == TextureSource::Kind::Pass && !readsCube(technique, stage) &&
                needed.insert(stage.texture.pass).second)
                visit(findPass(technique, stage.texture.pass)->stages);
    };
    visit(technique.stages);
    return needed;
}

// Why the main chain's multi-pass form cannot combine in the output itself ("" when it can): the output
// must hold what the accumulation would, bit for bit, and the present pass must have nothing to add.
std::string whyMultiPassNeedsAccumulation(const Technique& technique, const CompileOptions& options) {
    if (options.outputStorage != options.intermediate)
        return options.outputStorage ? "the output stores " + std::string(intermediateName(*options.outputStorage)) +
                                           ", not the intermediate precision"
                                     : "";
    if (technique.blending.enable) return "the technique blends its result into the target";
    if (technique.alphaTest.alphaToCoverage) return "alpha to coverage needs the present pass's samples";
    const DepthTest& depth = technique.depth;
    if (!depth.test || !depth.write ||
        (depth.function != CompareFunction::Less && depth.function != CompareFunction::LessOrEqual))
        return "the depth state does not keep only the nearest fragment (LESS or LEQUAL with writes)";
    for (int i = 1; i < static_cast<int>(technique.stages.size()); ++i)
        if (!lowerStageToBlend(effectiveCombine(technique.stages[static_cast<std::size_t>(i)], i),
                               i, clamps(options.intermediate), technique.valueRange)
                 .stage)
            return "main stage " + std::to_string(i) + " has no blend form and reads PREVIOUS from a target";
    return "";
}

void lowerMultiPass(const Technique& technique, const CompileOptions& options, int limit, Plan& plan) {
    const IntermediatePrecision precision = options.intermediate;
    if (technique.valueRange == ValueRange::Unbounded && clamps(precision))
        throw Error("technique \"" + technique.name +
                    "\": its UNBOUNDED stage values cannot combine in an RGBA8 intermediate, which clamps them "
                    "to [0, 1]; its multi-pass form needs rgba16f or rgba32f");
    const auto needed = sameFragmentTargetsNeeded(technique);
    const auto read = passesRead(technique);
    for (const auto* extra : orderExtraPasses(technique))
        if (extra->target == PassTarget::CubeMap) {
            if (read.count(extra->name)) lowerCubePass(technique, *extra, limit, plan);
        } else if (extra->target == PassTarget::SameFragment && needed.count(extra->name))
            lowerChainMultiPass(technique, extra->name, extra->stages,
                                passResultTarget(technique, plan, extra->name), precision, plan);
    const std::string needsAccumulation = whyMultiPassNeedsAccumulation(technique, options);
    if (options.outputStorage && needsAccumulation.empty()) {
        const std::size_t first = plan.passes.size();
        lowerChainMultiPass(technique, "main", technique.stages, kOutputTarget, precision, plan);
        plan.passes[first].depth = technique.depth;
        plan.notes.push_back("the main chain combines in the output, which stores " +
                             std::string(intermediateName(precision)) +
                             " as the accumulation would: no accumulation target and no present pass");
        if (!framebufferPasses(technique).empty())
            plan.notes.push_back("FRAMEBUFFER passes drawn after the main chain, each with its own alpha test "
                                 "and blending");
        appendFramebufferPasses(technique, plan);
        return;
    }
    if (options.outputStorage)
        plan.notes.push_back("the main chain combines in an accumulation target: " + needsAccumulation);
    lowerChainMultiPass(technique, "main", technique.stages, accumulationTarget(plan), precision, plan);
    plan.passes.push_back(
        PlanPass{.name = "present",
                 .target = kOutputTarget,
                 .program = {.chain = "main", .alphaTest = true, .readsAccumulationOnly = true},
                 .blend = techniqueBlend(technique),
                 .depth = technique.depth,
                 .reads = {accumulationTarget(plan)},
                 .why = "the accumulated colour into the output, with the technique's alpha test, "
                        "blending and depth state"});
    if (technique.blending.enable)
        plan.notes.push_back(
            "blending after an accumulation: the accumulation keeps the nearest fragment of the technique's own "
            "geometry at each pixel, so where its surface overlaps itself on screen one layer is blended, where "
            "the multi-texture form blends every layer in draw order; the error bound does not cover that");
    if (!framebufferPasses(technique).empty())
        plan.notes.push_back(
            "FRAMEBUFFER passes drawn after the present pass, each with its own alpha test and "
            "blending");
    appendFramebufferPasses(technique, plan);
}

// Alpha-to-coverage belongs to the pass that writes the output: only there are the samples of a
// multisampled output. In the multi-pass form the intermediates stay single-sample, so each pixel's colour is
// computed once and the present pass spreads its alpha over the samples, as the fused pass does.
void lowerAlphaToCoverage(const Technique& technique, Plan& plan) {
    if (!technique.alphaTest.alphaToCoverage) return;
    for (auto& pass : plan.passes)
        if (pass.target == kOutputTarget && pass.program.alphaTest && pass.program.chain == "main")
            pass.alphaToCoverage = true;
    plan.notes.push_back(
        "alpha to coverage in the pass that writes the output: with a 4x MSAA output, alpha covers 0 to 4 of "
        "each pixel's samples; a single-sample output keeps all or none" +
        std::string(plan.form == Form::MultiPass
                        ? "; the intermediates are single-sample: colour is computed once per pixel"
                        : ""));
    if (technique.alphaTest.sharpenCoverage)
        plan.notes.push_back(
            "coverage sharpened at the alpha test's reference: alpha becomes (alpha - reference) / "
            "fwidth(alpha) + 0.5, an antialiased alpha test, instead of the discard");
}

// A technique split into passes must alpha test where depth is first written and where the result is
// presented, each by the whole chain's alpha: the accumulation passes see only part of the chain, and a
// fragment that fails the test must neither hide what lies behind it nor be presented.
void lowerWholeChainAlphaTest(const Technique& technique, Plan& plan) {
    if (technique.alphaTest.function == CompareFunction::Always || technique.alphaTest.sharpenCoverage)
        return;
    bool split = false;
    for (auto& pass : plan.passes) {
        const PlanTarget::Kind kind = plan.kindOf(pass);
        if (pass.program.chain != "main") {
            // A same-fragment pass's result is read at the fragments the main chain keeps: its first pass
            // (which writes the depth its later stages test EQUAL) discards by the main chain's alpha too, or
            // where a front face is discarded its value would stay in front of the face that shows behind it.
            // The chain is evaluated for that alpha with the extra passes inlined: their targets are not
            // written yet.
            if (pass.clear && kind == PlanTarget::Kind::PassResult) {
                pass.program.alphaTest = true;
                pass.program.alphaTestsWholeChain = true;
                pass.program.fusesExtraPasses = true;
                split = true;
            }
            continue;
        }
        // The accumulation's first pass, or the output's where the chain combines there (the fused and
        // framebuffer passes are never marked cleared).
        const bool firstDepthWrite =
            pass.clear && (kind == PlanTarget::Kind::Accumulation || kind == PlanTarget::Kind::Output);
        if (!firstDepthWrite && !pass.program.readsAccumulationOnly) continue;
        pass.program.alphaTest = true;
        pass.program.alphaTestsWholeChain = true;
        split = true;
    }
    if (split)
        plan.notes.push_back(
            "the alpha test discards by the whole chain's alpha, evaluated again in the pass "
            "that first writes depth (of the accumulation and of each same-fragment pass) and in the "
            "present pass, so that what lies behind a discarded fragment shows");
}

} // namespace

Plan compile(const Technique& technique, const CompileOptions& options, const DeviceCapabilities& device) {
    checkChain(technique, technique.stages, "main");
    for (const auto& pass : technique.passes)
        checkChain(technique, pass.stages, "pass \"" + pass.name + "\"");
    orderExtraPasses(technique); // throws on a cycle

    Plan plan;
    plan.technique = technique.name;
    plan.requested = options.form;
    plan.intermediate = options.intermediate;
    // Every pass pushes its descriptors: two uniform blocks, then one sampler per unit.
    const auto deviceLimit = std::min(device.maxPerStageSamplers, device.maxPushDescriptors - 2);
    const auto limit =
        static_cast<int>(options.maxSamplers ? std::min(options.maxSamplers, deviceLimit) : deviceLimit);
    if (limit < 2) throw Error("device sampler limit " + std::to_string(limit) + " is too small");
    if (options.form == Form::Auto)
        plan.notes.push_back(
            "AUTO: lowered as MULTITEXTURE here; the renderer measures both forms to choose");
    plan.form = options.form == Form::MultiPass ? Form::MultiPass : Form::MultiTexture;
    noteUnreadPasses(technique, plan);
    if (plan.form == Form::MultiTexture)
        lowerMultiTexture(technique, limit, plan);
    else
        lowerMultiPass(technique, options, limit, plan);
    const bool usesAccumulation = std::any_of(plan.passes.begin(), plan.passes.end(), [&](const PlanPass& pass) {
        return plan.kindOf(pass) == PlanTarget::Kind::Accumulation;
    });
    if (usesAccumulation && plan.form == Form::MultiTexture) {
        plan.passes.push_back(
            PlanPass{.name = "present",
                     .target = kOutputTarget,
                     .program = {.chain = "main", .alphaTest = true, .readsAccumulationOnly = true},
                     .blend = techniqueBlend(technique),
                     .depth = technique.depth,
                     .reads = {accumulationTarget(plan)},
                     .why = "the split runs' result into the output"});
        appendFramebufferPasses(technique, plan);
    }
    lowerWholeChainAlphaTest(technique, plan);
    lowerAlphaToCoverage(technique, plan);
    return plan;
}

} // namespace texgraph
