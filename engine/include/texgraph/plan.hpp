// The physical result of lowering a technique: an ordered list of passes, each with the stages it evaluates,
// the target it renders into, how it meets what is there (blend and depth state), what it reads, and why it
// exists. compile() makes it; a renderer runs it. It prints as stable text and as Graphviz.
#pragma once

#include "texgraph/device_capabilities.hpp"
#include "texgraph/technique.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace texgraph {

enum class Form {
    MultiTexture, // every stage fused into one generated fragment shader
    MultiPass,    // one pass per stage, combined in the framebuffer by blend state
    Auto,         // whichever measured faster on this device, among the forms that meet the accuracy asked
};

// Precision of the accumulation target that multi-pass stages combine in (legacy hardware: RGBA8).
enum class IntermediatePrecision { Rgba8, Rgba16F, Rgba32F };

enum class BlendOp { Add, Subtract, ReverseSubtract };

struct PassBlend {
    bool enable = false;
    BlendFactor srcColor = BlendFactor::One, dstColor = BlendFactor::Zero;
    BlendOp colorOp = BlendOp::Add;
    BlendFactor srcAlpha = BlendFactor::One, dstAlpha = BlendFactor::Zero;
    BlendOp alphaOp = BlendOp::Add;
    // The blend constant: `constantStage`'s TEXTURE_ENV_COLOR, or the technique's blending.constant when
    // constantStage is -1.
    bool usesConstant = false;
    int constantStage = -1;
    bool operator==(const PassBlend&) const = default;
};

// What a pass's fragment shader computes: a run of stages, what PREVIOUS starts as, and what it writes.
struct PassProgram {
    std::string chain;       // "main" or an extra pass's name: whose stages these are
    std::vector<int> stages; // indices into that chain's stages
    enum class Start { Primary, ReadAccumulation } start = Start::Primary; // PREVIOUS before the first stage
    // Blended multi-pass stage: the shader writes this stage's source term instead of the combined result.
    bool writesBlendSource = false;
    bool fusesExtraPasses = false; // multi-texture: extra passes' chains are evaluated inline
    bool alphaTest = false;        // the technique's alpha test runs in this pass
    // The alpha test compares the alpha of the whole main chain, evaluated here for the purpose, not the
    // value the pass writes: in the pass that first writes depth and in the present pass of a split
    // technique, so that a fragment the test discards leaves what lies behind it visible (the accumulation
    // would otherwise hold the nearest fragment's colour, hole or not).
    bool alphaTestsWholeChain = false;
    bool readsAccumulationOnly = false; // the present pass: PREVIOUS is the accumulation, no stages
    // FRAMEBUFFER passes folded into this shader: after the chain (and its alpha test), each one's chain is
    // evaluated, alpha tested and blended over the result so far by its own factors, in order, clamped to
    // [0, 1] as a fixed-point framebuffer holds each pass's result.
    std::vector<std::string> framebufferPasses;
    bool operator==(const PassProgram&) const = default;
};

// What a pass renders into or samples, by index into Plan::targets. Target 0 is always the output.
using TargetId = std::uint32_t;
inline constexpr TargetId kOutputTarget = 0;

// A target the plan's passes share: what it holds, its size and format, and whose depth buffer it tests
// against. A renderer makes each one once and keeps it from frame to frame.
struct PlanTarget {
    enum class Kind {
        Output,       // the renderer's target, in its own format and size
        Accumulation, // multi-pass stages combine here; owns the depth buffer the other intermediates share
        Scratch,      // a stage that cannot blend computes here, reading the accumulation as PREVIOUS
        PassResult,   // a same-fragment extra pass's result, read at the fragment
        CubeMap,      // a cube-map extra pass's result: six faces, sampled by direction
    };
    Kind kind = Kind::Output;
    std::string pass;           // PassResult and CubeMap: the extra pass whose result it holds
    std::uint32_t cubeSize = 0; // CubeMap: each face's width and height; the others are the output's size
    // Intermediates are in the plan's intermediate precision. Depth: the accumulation owns a buffer, the
    // scratch and pass results test against it (every multi-pass target draws the same geometry), cube maps
    // and the output have their own.
    std::optional<TargetId> depthFrom;
    bool operator==(const PlanTarget&) const = default;
};

// How the plan's text names a target: "output", "accumulation", "scratch", or the extra pass's name.
std::string_view targetName(const PlanTarget& target);

struct PlanPass {
    std::string name;
    // A CubeMap target is drawn six times, its box once into each face.
    TargetId target = kOutputTarget;
    bool clear = false;
    PassProgram program;
    PassBlend blend;
    DepthTest depth;
    // Intermediate targets this pass samples: same-fragment results and the accumulation are read at the
    // fragment; cube maps are sampled by direction through a texture unit.
    std::vector<TargetId> reads;
    // After the pass, this target holds what the scratch target holds (the new PREVIOUS): a renderer may copy
    // it there or, as texgraph's does, swap the two targets' roles from here on.
    std::optional<TargetId> copyScratchTo;
    std::string why;
    // The pass's alpha also masks the output's samples (the technique's alphaTest.alphaToCoverage); set on
    // the pass that writes the output, since coverage is a property of the multisampled output.
    bool alphaToCoverage = false;
    bool operator==(const PlanPass&) const = default;
};

struct Plan {
    std::string technique;
    Form form = Form::MultiTexture;      // the form the passes are in (never Auto)
    Form requested = Form::MultiTexture; // what was asked for
    IntermediatePrecision intermediate = IntermediatePrecision::Rgba16F;
    std::vector<PlanTarget> targets{PlanTarget{}}; // [kOutputTarget] is the output
    std::vector<PlanPass> passes;
    std::vector<std::string> notes; // decisions worth reading: splits, fallbacks, the AUTO choice

    const PlanTarget& targetOf(const PlanPass& pass) const { return targets.at(pass.target); }
    PlanTarget::Kind kindOf(const PlanPass& pass) const { return targetOf(pass).kind; }
    // The target of that kind (and extra pass, for PassResult and CubeMap), if the plan has one.
    std::optional<TargetId> findTarget(PlanTarget::Kind kind, std::string_view pass = {}) const;
    bool operator==(const Plan&) const = default;

    std::string text() const; // stable, line-oriented: golden-tested
    std::string dot() const;  // Graphviz
};

struct CompileOptions {
    Form form = Form::MultiTexture;
    IntermediatePrecision intermediate = IntermediatePrecision::Rgba16F;
    std::uint32_t maxSamplers = 0; // 0: the device's maxPerStageDescriptorSamplers
    // What the output stores, where the caller knows it: a single-sample target holding exactly the
    // intermediate precision lets the multi-pass form combine in the output itself, as OpenGL's multi-pass
    // rendering does, with no accumulation target and no present pass, where the technique allows it (every
    // stage blends, no blending into the target, a depth test that keeps the nearest fragment, no alpha to
    // coverage); a note says why not otherwise.
    std::optional<IntermediatePrecision> outputStorage;
};

// The worst error the multi-pass form can add to the fused one: every stage stored in the intermediate.
double multiPassErrorBound255(const Technique& technique, IntermediatePrecision intermediate);

// Lowers `technique` into passes for the device. Throws texgraph::Error naming the stage or pass for a
// technique that cannot be rendered as written. Form::Auto is resolved by the renderer (it measures); here it
// lowers to MultiTexture with a note.
Plan compile(const Technique& technique, const CompileOptions& options, const DeviceCapabilities& device);

std::string_view formName(Form form);
std::optional<Form> formFromName(std::string_view name);
std::string_view intermediateName(IntermediatePrecision precision);
std::optional<IntermediatePrecision> intermediateFromName(std::string_view name);

} // namespace texgraph
