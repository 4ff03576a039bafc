#include "shaders/shader_generator.hpp"

#include "lowering/blend_lowering.hpp"
#include "shaders/technique_interface.hpp"
#include "texgraph/combine_table.hpp"
#include "texgraph/error.hpp"
#include "texgraph/technique_names.hpp"
#include "util/json_path.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <iomanip>
#include <sstream>

namespace texgraph {
namespace {

std::string replaceAll(std::string text, std::string_view from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

// A float as GLSL reads it back exactly (nine significant digits round-trip).
std::string floatLiteral(float value) {
    std::ostringstream out;
    out << std::setprecision(9) << std::showpoint << value;
    return out.str();
}

std::string number(int value) {
    return std::to_string(value);
}

bool isPerVertexTexgen(const TexCoordDesc& texCoord) {
    return generatesCoordinates(texCoord) && texCoord.evaluation == Evaluation::PerVertex;
}

std::string compareGlsl(CompareFunction function); // the alpha test's comparison of a with r

// What the vertex shader hands the tessellator per control point (the mesh's vertices): the vertex inputs,
// in location order. The control shader passes them on, the evaluation shader interpolates them.
struct ControlPointAttribute {
    const char* type;
    const char* name;
};

// Everything one pass's shaders need, gathered before any code is written.
class PassBuilder {
public:
    PassBuilder(const Technique& technique, const Plan& plan, const PlanPass& pass)
        : technique_(technique), plan_(plan), pass_(pass) {}

    GeneratedPass build();

private:
    int slotOf(const std::string& chain, int stage);
    void collectSlots(const std::string& chain, const std::vector<int>& stages, bool inlinePasses);
    std::string textureValue(int slot);
    std::string texelValue(int slot); // textureValue clamped to [0, 1]
    std::optional<std::string> sharedFetch(int slot, const char* uv);
    std::string coordinate(int slot);
    std::string primaryExpression(PrimaryColor primary);
    std::string sourceValue(const CombineSource& source, const std::string& chain, int stage);
    std::string argument(const CombineChannel& channel, int index, bool alpha, const std::string& chain,
                         int stage);
    void emitStage(std::ostringstream& out, const std::string& chain, int stage, bool writesBlendSource);
    void emitChainFunction(std::ostringstream& out, const std::string& chain);
    void emitFramebufferPass(std::ostringstream& out, const std::string& name);
    std::string vertexShader() const;
    std::string fragmentShader();

    const Technique& technique_;
    const Plan& plan_;
    const PlanPass& pass_;
    std::vector<StageSlot> slots_;
    std::vector<int> unitSlots_;
    std::vector<TargetId> reads_;
    std::vector<int> identityMatrixSlots_;
    TargetId planTarget(PlanTarget::Kind kind, const std::string& pass = {}) const;
    std::vector<std::string> inlineChains_;       // extra passes evaluated as functions, in dependency order
    std::vector<int> perVertexSlots_;             // texgen evaluated in the vertex shader
    std::vector<PrimaryColor> perVertexLighting_; // lit primaries evaluated in the vertex shader: vLit<i>
    int litVarying(PrimaryColor primary);
    std::string perVertexDeclarations(const char* direction) const;
    bool readsUvSet(int set) const;
    std::vector<ControlPointAttribute> controlPoints() const;
    std::string controlPointDeclarations(const char* direction, const char* prefix, bool array) const;
    bool usesCubeUnits_ = false;
    bool usesShadingNormal_ = false; // a primary colour or lit stage of this pass reads shadingNormal()
    bool usesImageLighting_ = false; // a stage's function is lit by the frame's image lighting
    // Whether this pass samples the technique's bump map: it bumps, and a primary needs the normal.
    bool bumps() const { return usesShadingNormal_ && technique_.bump.variant != BumpVariant::None; }
    // A CLEARCOAT stage may light its coat at a normal map of its own (coatNormal), in the mesh's tangent
    // frame: the pass then carries the frame even where it does not bump.
    bool usesCoatNormal_ = false;
    bool carriesTangentFrame() const { return bumps() || usesCoatNormal_; }
    std::string shadingNormalFunctions() const;
    std::string tangentSpaceNormalFunction() const;
    // A chain's GLSL function: chain_main, or chain_pass<i> for extra pass i (a pass's name is any string).
    std::string chainFunction(const std::string& chain) const;
    std::string coatNormalFunction() const;
    // Whether this pass draws the technique's meshes through the tessellator (displacement mapping). Every
    // pass that draws them does, the present pass included: its depth test and coverage must be those of the
    // displaced surface. Cube-map passes draw their own box.
    bool tessellates() const {
        return technique_.displacement.tessellationLevel > 0 && plan_.kindOf(pass_) != PlanTarget::Kind::CubeMap;
    }
    std::string vertexBody() const;
    std::string tessellatedInputs() const;
    std::string tessControlShader() const;
    std::string tessEvaluationShader() const;
    int displacementBinding() const {
        return kFirstUnitBinding + static_cast<int>(unitSlots_.size() + reads_.size()) + (bumps() ? 1 : 0);
    }
    // The prefiltered cube, then the albedo table, after every other binding.
    int imageLightingBinding() const { return displacementBinding() + (tessellates() ? 1 : 0); }
};

TargetId PassBuilder::planTarget(PlanTarget::Kind kind, const std::string& pass) const {
    if (auto target = plan_.findTarget(kind, pass)) return *target;
    throw Error("plan \"" + plan_.technique + "\": pass \"" + pass_.name + "\" reads " +
                (pass.empty() ? "the accumulation" : "pass \"" + pass + "\"") + ", which the plan has no target for");
}

const ExtraPass& extraPass(const Technique& technique, const std::string& name) {
    for (const auto& pass : technique.passes)
        if (pass.name == name) return pass;
    throw Error("no extra pass \"" + name + "\"");
}

} // namespace

bool readsCubeMap(const Technique& technique, const TextureSource& texture) {
    return texture.kind == TextureSource::Kind::Pass &&
           extraPass(technique, texture.pass).target == PassTarget::CubeMap;
}

// Whether a stage samples a cube: a cube-map pass's result or an environment cube map.
bool samplesCube(const Technique& technique, const TextureSource& texture) {
    return readsCubeMap(technique, texture) || (texture.kind == TextureSource::Kind::Environment &&
                                                texture.environment.map == EnvironmentMapKind::Cube);
}

const std::vector<Stage>& chainStages(const Technique& technique, const std::string& chain) {
    return chain == "main" ? technique.stages : extraPass(technique, chain).stages;
}

PrimaryColor chainPrimary(const Technique& technique, const std::string& chain) {
    return chain == "main" ? technique.primary : extraPass(technique, chain).primary;
}

const AlphaTest& chainAlphaTest(const Technique& technique, const std::string& chain) {
    if (chain == "main") return technique.alphaTest;
    const ExtraPass& pass = extraPass(technique, chain);
    return pass.target == PassTarget::Framebuffer ? pass.alphaTest : technique.alphaTest;
}

const Blending& chainBlending(const Technique& technique, const std::string& chain) {
    if (chain == "main") return technique.blending;
    const ExtraPass& pass = extraPass(technique, chain);
    return pass.target == PassTarget::Framebuffer ? pass.blending : technique.blending;
}

namespace {

int PassBuilder::slotOf(const std::string& chain, int stage) {
    const StageSlot wanted{chain, stage};
    const auto found = std::find(slots_.begin(), slots_.end(), wanted);
    if (found != slots_.end()) return static_cast<int>(found - slots_.begin());
    if (static_cast<int>(slots_.size()) >= kMaxStageSlots)
        throw Error("technique \"" + technique_.name + "\": more than " + number(kMaxStageSlots) +
                    " stages in one pass");
    slots_.push_back(wanted);
    const int slot = static_cast<int>(slots_.size()) - 1;
    const auto& stageDesc = chainStages(technique_, chain)[static_cast<std::size_t>(stage)];
    if (isPerVertexTexgen(stageDesc.texCoord)) perVertexSlots_.push_back(slot);
    return slot;
}

// Registers every stage the pass evaluates, the units they reference and (fused) the extra passes they read.
void PassBuilder::collectSlots(const std::string& chain, const std::vector<int>& stages, bool inlinePasses) {
    const auto& chainList = chainStages(technique_, chain);
    if (const PrimaryColor primary = chainPrimary(technique_, chain); primaryColorInfo(primary).perVertex)
        litVarying(primary);
    for (int stage : stages) {
        const auto& desc = chainList[static_cast<std::size_t>(stage)];
        if (desc.texture.kind == TextureSource::Kind::Pass && inlinePasses &&
            !readsCubeMap(technique_, desc.texture) &&
            std::find(inlineChains_.begin(), inlineChains_.end(), desc.texture.pass) == inlineChains_.end()) {
            const auto& extra = extraPass(technique_, desc.texture.pass);
            std::vector<int> all(extra.stages.size());
            for (std::size_t i = 0; i < all.size(); ++i)
                all[i] = static_cast<int>(i);
            collectSlots(extra.name, all, true);
            inlineChains_.push_back(extra.name); // after the chains it reads: functions are defined in order
        }
        slotOf(chain, stage);
        const Combine combine = effectiveCombine(desc, stage);
        for (const auto* channel : {&combine.rgb, &combine.alpha})
            for (const auto& source : channel->sources)
                if (source.kind == SourceKind::TextureUnit) slotOf(chain, source.unit);
    }
}

// The GLSL of a coordinate source, from the varyings both stages have (the vertex shader sets them from its
// inputs first), so per-vertex and per-pixel texgen are the same expression evaluated in different stages.
std::string sourceExpression(TexCoordSource source, const std::string& planes) {
    const std::string allPlanes = planes + "[0], " + planes + "[1], " + planes + "[2], " + planes + "[3]";
    switch (source) {
    case TexCoordSource::Uv0:
        return "vec4(vUv0, 0.0, 1.0)";
    case TexCoordSource::Uv1:
        return "vec4(vUv1, 0.0, 1.0)";
    case TexCoordSource::Uv2:
        return "vec4(vUv2, 0.0, 1.0)";
    case TexCoordSource::Uv3:
        return "vec4(vUv3, 0.0, 1.0)";
    case TexCoordSource::ObjectLinear:
        return "texgenLinear(" + allPlanes + ", vec4(vObjectPosition, 1.0))";
    case TexCoordSource::EyeLinear:
        return "texgenLinear(" + allPlanes + ", vec4(vEyePosition, 1.0))";
    case TexCoordSource::SphereMap:
        return "texgenSphereMap(vEyePosition, vEyeNormal)";
    case TexCoordSource::ReflectionMap:
        return "texgenReflectionMap(vEyePosition, vEyeNormal)";
    case TexCoordSource::NormalMap:
        return "texgenNormalMap(vEyePosition, vEyeNormal)";
    case TexCoordSource::EnvironmentCube:
        return "environmentCube(environmentReflection(vEyePosition, vEyeNormal))";
    case TexCoordSource::EnvironmentSphere:
        return "environmentSphere(environmentReflection(vEyePosition, vEyeNormal))";
    case TexCoordSource::EnvironmentLatLong:
        return "environmentLatLong(environmentReflection(vEyePosition, vEyeNormal))";
    case TexCoordSource::EnvironmentParaboloidFront:
        return "environmentParaboloid(environmentReflection(vEyePosition, vEyeNormal), 0)";
    case TexCoordSource::EnvironmentParaboloidBack:
        return "environmentParaboloid(environmentReflection(vEyePosition, vEyeNormal), 1)";
    }
    return "vec4(0.0)";
}

// A stage's (s, t, r, q): its source's, or with texgen per coordinate, each generated coordinate from its
// mode's expression and the others from the source.
std::string coordinateExpression(const TexCoordDesc& texCoord, const std::string& planes) {
    const std::string base = sourceExpression(texCoord.source, planes);
    bool perCoordinate = false;
    for (TexGenMode mode : texCoord.perCoordinate)
        perCoordinate = perCoordinate || mode != TexGenMode::Off;
    if (!perCoordinate) return base;
    std::string expression = "vec4(";
    constexpr const char* kComponents[] = {".x", ".y", ".z", ".w"};
    for (std::size_t i = 0; i < 4; ++i) {
        const TexGenMode mode = texCoord.perCoordinate[i];
        expression += (i ? ", " : "") +
                      (mode == TexGenMode::Off ? base : sourceExpression(texGenModeSource(mode), planes)) +
                      kComponents[i];
    }
    return expression + ")";
}

// The texel every fetch of `texture` returns, where that is known without sampling: a checker whose two
// colours are one colour of zeros and ones (the glTF lowering's white texel for a stage that reads only its
// constant), which every storage, colour space, level and filter keeps exactly. A border shows its own
// colour and anisotropic filtering sums weights that need not make one, so those sample.
std::optional<std::string> uniformTexel(const TextureSource& texture, const SamplerDesc& sampler) {
    if (texture.kind != TextureSource::Kind::Procedural ||
        texture.procedural.kind != ProceduralKind::Checker ||
        texture.procedural.colorA != texture.procedural.colorB || sampler.maxAnisotropy > 1.0f ||
        sampler.wrapU == Wrap::ClampToBorder || sampler.wrapV == Wrap::ClampToBorder)
        return std::nullopt;
    const glm::vec4 color = texture.procedural.colorA;
    for (int c = 0; c < 4; ++c)
        if (color[c] != 0.0f && color[c] != 1.0f) return std::nullopt;
    const BaseFormatInfo& info = baseFormatInfo(texture.baseFormat);
    std::string texel = "vec4(";
    for (std::size_t i = 0; i < 4; ++i) {
        const SwizzleSource source = info.swizzle[i];
        const int stored = static_cast<int>(source) - static_cast<int>(SwizzleSource::Channel0);
        const float value = source == SwizzleSource::Zero  ? 0.0f
                            : source == SwizzleSource::One ? 1.0f
                                                           : color[sourceChannelOf(info, stored)];
        texel += std::string(i ? ", " : "") + (value == 1.0f ? "1.0" : "0.0");
    }
    return texel + ")";
}

// The GLSL that gives a texel of `read`'s base format from a texel of the same image read through a view of
// base format `bound`, or nothing where that view lacks what `read` keeps. A view of RGB or RGBA shows the
// image's channels as stored (a grey image's grey in R, G and B), RGB's without alpha; each stored channel of
// `read` holds the image channel the base-format table says (sourceChannelOf). INTENSITY is stored linear
// whatever the image, so it shares only a linear view; ALPHA takes the first channel of an image without
// alpha, which no view shows.
std::optional<std::string> texelFromView(BaseFormat bound, BaseFormat read, ColorSpace space,
                                         const std::string& fetch) {
    if (bound == read) return fetch;
    if ((bound != BaseFormat::Rgb && bound != BaseFormat::Rgba) || read == BaseFormat::Alpha ||
        (read == BaseFormat::Intensity && space != ColorSpace::Linear))
        return std::nullopt;
    const BaseFormatInfo& info = baseFormatInfo(read);
    // vec4(fetch.rrr, 1.0): runs of components from the fetch under one swizzle. One fetch, however many
    // times it is written: the compiler merges equal texture() calls.
    std::string texel = "vec4(", run;
    const auto endRun = [&] {
        if (run.empty()) return;
        texel += (texel.back() == '(' ? "" : ", ") + fetch + "." + run;
        run.clear();
    };
    for (const SwizzleSource source : info.swizzle) {
        if (source == SwizzleSource::Zero || source == SwizzleSource::One) {
            endRun();
            texel += std::string(texel.back() == '(' ? "" : ", ") +
                     (source == SwizzleSource::One ? "1.0" : "0.0");
            continue;
        }
        const int channel =
            sourceChannelOf(info, static_cast<int>(source) - static_cast<int>(SwizzleSource::Channel0));
        if (channel == 3 && bound == BaseFormat::Rgb) return std::nullopt; // RGB's view has no alpha
        run += "rgba"[channel];
    }
    endRun();
    return texel + ")";
}

// The varying of a coordinate that is a UV set as is (q = 1), or nullptr.
const char* plainUvVarying(const TexCoordDesc& texCoord) {
    for (TexGenMode mode : texCoord.perCoordinate)
        if (mode != TexGenMode::Off) return nullptr;
    switch (texCoord.source) {
    case TexCoordSource::Uv0:
        return "vUv0";
    case TexCoordSource::Uv1:
        return "vUv1";
    case TexCoordSource::Uv2:
        return "vUv2";
    case TexCoordSource::Uv3:
        return "vUv3";
    default:
        return nullptr;
    }
}

std::string PassBuilder::coordinate(int slot) {
    const auto& [chain, stage] = slots_[static_cast<std::size_t>(slot)];
    const auto& texCoord = chainStages(technique_, chain)[static_cast<std::size_t>(stage)].texCoord;
    if (isPerVertexTexgen(texCoord)) return "vTexCoord" + number(slot);
    return coordinateExpression(texCoord, "pass.stages[" + number(slot) + "].planes");
}

// Texel values enter the stages clamped to [0, 1], as a fixed-point texture unit holds them: float textures
// (HDR environment maps) saturate, and every form computes the same (a blended pass's source would otherwise
// carry values that the fused shader's clamped result does not). With UNBOUNDED values a float texture's
// colour above 1 (an HDR sky) is kept; its alpha is still clamped.
std::string PassBuilder::texelValue(int slot) {
    if (technique_.valueRange == ValueRange::Unbounded)
        return "clamp(" + textureValue(slot) + ", vec4(0.0), vec4(1e30, 1e30, 1e30, 1.0))";
    return "clamp(" + textureValue(slot) + ", 0.0, 1.0)";
}

std::string PassBuilder::textureValue(int slot) {
    const auto& [chain, stage] = slots_[static_cast<std::size_t>(slot)];
    const auto& texture = chainStages(technique_, chain)[static_cast<std::size_t>(stage)].texture;
    if (texture.kind == TextureSource::Kind::Pass && !readsCubeMap(technique_, texture)) {
        if (pass_.program.fusesExtraPasses) return chainFunction(texture.pass) + "()";
        const TargetId target = planTarget(PlanTarget::Kind::PassResult, texture.pass);
        const auto read = std::find(reads_.begin(), reads_.end(), target);
        const int index = static_cast<int>(read - reads_.begin());
        if (read == reads_.end()) reads_.push_back(target);
        return "texelFetch(targetRead" + number(index) + ", ivec2(gl_FragCoord.xy), 0)";
    }
    const Stage& stageDesc = chainStages(technique_, chain)[static_cast<std::size_t>(stage)];
    if (std::optional<std::string> uniform = uniformTexel(texture, stageDesc.sampler)) return *uniform;
    const char* uv = plainUvVarying(stageDesc.texCoord);
    const bool plainUv =
        uv && stageDesc.textureMatrix == glm::mat4(1.0f) && !samplesCube(technique_, texture);
    if (plainUv)
        if (std::optional<std::string> shared = sharedFetch(slot, uv)) {
            identityMatrixSlots_.push_back(slot);
            return *shared;
        }
    int unit = static_cast<int>(std::find(unitSlots_.begin(), unitSlots_.end(), slot) - unitSlots_.begin());
    if (unit == static_cast<int>(unitSlots_.size())) unitSlots_.push_back(slot);
    if (samplesCube(technique_, texture)) {
        usesCubeUnits_ = true;
        return "sampleCubeUnit(textureUnit" + number(unit) + ", pass.stages[" + number(slot) +
               "].textureMatrix * " + coordinate(slot) + ")";
    }
    // Lat/long maps are sampled with gradients of their own (environment_lookup.glsl).
    if (chainStages(technique_, chain)[static_cast<std::size_t>(stage)].texCoord.source ==
        TexCoordSource::EnvironmentLatLong)
        return "sampleLatLongUnit(textureUnit" + number(unit) + ", pass.stages[" + number(slot) +
               "].textureMatrix * " + coordinate(slot) + ")";
    // A UV set under the identity matrix is sampled at the UV itself: the matrix product and the divide by
    // q = 1 would compute the same coordinate, exactly, at a mat4 product and a divide per stage and
    // fragment. The matrix is then part of the shader, so the frame's must stay the identity.
    if (plainUv) {
        identityMatrixSlots_.push_back(slot);
        return "texture(textureUnit" + number(unit) + ", " + uv + ")";
    }
    // The texture matrix applies to (s, t, r, q); the divide by q makes it projective.
    return "sampleUnit(textureUnit" + number(unit) + ", pass.stages[" + number(slot) + "].textureMatrix * " +
           coordinate(slot) + ")";
}

// A texture unit that already fetches what `slot` reads: the same image at the same UV set under the identity
// matrix through the same sampler, seen through a view its texel can be made from (glTF packs occlusion,
// roughness and metalness into one image, which the lowering reads as LUMINANCE and as RGB). The slot then
// takes no unit of its own, and the fetch is made once. Border colours are converted per view, so a border
// sampler keeps its own unit.
std::optional<std::string> PassBuilder::sharedFetch(int slot, const char* uv) {
    const auto& [chain, stage] = slots_[static_cast<std::size_t>(slot)];
    const Stage& wanted = chainStages(technique_, chain)[static_cast<std::size_t>(stage)];
    for (const Wrap wrap : {wanted.sampler.wrapU, wanted.sampler.wrapV})
        if (wrap == Wrap::ClampToBorder) return std::nullopt;
    for (std::size_t unit = 0; unit < unitSlots_.size(); ++unit) {
        const auto& [boundChain, boundStage] = slots_[static_cast<std::size_t>(unitSlots_[unit])];
        const Stage& bound = chainStages(technique_, boundChain)[static_cast<std::size_t>(boundStage)];
        const char* boundUv = plainUvVarying(bound.texCoord);
        if (!boundUv || std::string_view(boundUv) != uv || bound.textureMatrix != glm::mat4(1.0f) ||
            bound.sampler != wanted.sampler || samplesCube(technique_, bound.texture))
            continue;
        TextureSource sameImage = bound.texture;
        sameImage.baseFormat = wanted.texture.baseFormat;
        if (sameImage != wanted.texture) continue;
        const std::string fetch = "texture(textureUnit" + number(static_cast<int>(unit)) + ", " + uv + ")";
        if (auto texel = texelFromView(bound.texture.baseFormat, wanted.texture.baseFormat,
                                       wanted.texture.colorSpace, fetch))
            return texel;
    }
    return std::nullopt;
}

int PassBuilder::litVarying(PrimaryColor primary) {
    const auto found = std::find(perVertexLighting_.begin(), perVertexLighting_.end(), primary);
    if (found != perVertexLighting_.end()) return static_cast<int>(found - perVertexLighting_.begin());
    perVertexLighting_.push_back(primary);
    return static_cast<int>(perVertexLighting_.size()) - 1;
}

// What litColor reflects as its diffuse and ambient colour: the material's, or with COLOR_MATERIAL the
// vertex colour (interpolated for per-pixel lighting, the vertex's own per vertex).
std::string diffuseColorOf(const Technique& technique) {
    return technique.material.colorMaterial ? "vColor" : "pass.materialDiffuse";
}

// litColor's weights for a lit primary: which of the diffuse and specular terms it keeps.
std::string lightingWeights(PrimaryColor primary) {
    const PrimaryColorInfo info = primaryColorInfo(primary);
    return "vec2(" + std::string(info.diffuseWeight > 0.0 ? "1.0" : "0.0") + ", " +
           (info.specularWeight > 0.0 ? "1.0" : "0.0") + ")";
}

std::string PassBuilder::primaryExpression(PrimaryColor primary) {
    const PrimaryColorInfo info = primaryColorInfo(primary);
    if (primary == PrimaryColor::VertexColor) return "vColor";
    if (primary == PrimaryColor::SurfaceNormal) {
        usesShadingNormal_ = true;
        return "vec4(0.5 * shadingNormal() + 0.5, 1.0)";
    }
    if (primary == PrimaryColor::SurfacePosition) return "vec4(vWorldPosition, 1.0)";
    if (primary == PrimaryColor::SurfaceTexCoord0) return "vec4(fract(vUv0), 0.0, 1.0)";
    if (primary == PrimaryColor::SurfaceTexCoord1) return "vec4(fract(vUv1), 0.0, 1.0)";
    if (!info.lit) return "pass.materialDiffuse";
    if (info.perVertex) {
        const std::string index = number(litVarying(primary));
        // Two-sided lighting: each vertex is lit on both sides and the fragment takes its face's colour.
        return technique_.lightModel.twoSide ? "(gl_FrontFacing ? vLit" + index + " : vLitBack" + index + ")"
                                             : "vLit" + index;
    }
    // Per pixel through the shading normal, bumped or not: its fallback for a normal without length is the
    // triangle's own.
    usesShadingNormal_ = true;
    return "litColor(vWorldPosition, shadingNormal(), " + lightingWeights(primary) + ", " +
           diffuseColorOf(technique_) + ")";
}

// The shading normal: the interpolated vertex normal (the face's own where it has no length), perturbed by
// the bump variant. Every step has a fallback, so no input (a NaN height, zero tangents, degenerate uv)
// makes a NaN normal.
std::string PassBuilder::shadingNormalFunctions() const {
    std::ostringstream out;
    out << R"(vec3 safeNormalize(vec3 v, vec3 fallback) {
    float lengthSquared = dot(v, v);
    return lengthSquared > 1e-30 && lengthSquared < 1e30 ? v * inversesqrt(lengthSquared) : fallback;
}

// The triangle's own normal, on the viewer's side.
vec3 faceNormal() {
    vec3 n = safeNormalize(cross(dFdx(vWorldPosition), dFdy(vWorldPosition)), vec3(0.0, 0.0, 1.0));
    return dot(n, frame.eyePosition.xyz - vWorldPosition) < 0.0 ? -n : n;
}

)";
    const BumpVariant variant = technique_.bump.variant;
    // Two-sided lighting turns the normal of back-facing fragments around, as GL_LIGHT_MODEL_TWO_SIDE does.
    // The surface's own normal, unbumped: what CLEARCOAT lights a coat without a normal map of its own at.
    out << "vec3 surfaceNormal() {\n    return safeNormalize("
        << (technique_.lightModel.twoSide ? "gl_FrontFacing ? vWorldNormal : -vWorldNormal" : "vWorldNormal")
        << ", faceNormal());\n}\n\n";
    if (carriesTangentFrame()) out << tangentSpaceNormalFunction();
    out << "vec3 shadingNormal() {\n    vec3 n = surfaceNormal();\n";
    if (!bumps()) {
        out << "    return n;\n}\n\n";
        return out.str() + coatNormalFunction();
    }
    out << "    // " << bumpVariantName(variant) << " (" << bumpStorageName(technique_.bump.storage) << ")\n";
    switch (variant) {
    case BumpVariant::Precomputed:
        out << "    vec2 slope = texture(bumpMap, vUv0).ra * pass.bump.x;\n";
        break;
    case BumpVariant::ForwardDifference:
        out << "    vec2 d = 1.0 / vec2(textureSize(bumpMap, 0));\n"
               "    float h = texture(bumpMap, vUv0).r;\n"
               "    vec2 slope = pass.bump.x * vec2(texture(bumpMap, vUv0 + vec2(d.x, 0.0)).r - h,\n"
               "                                    texture(bumpMap, vUv0 + vec2(0.0, d.y)).r - h) / d;\n";
        break;
    case BumpVariant::CentralDifference:
        out << "    vec2 d = 1.0 / vec2(textureSize(bumpMap, 0));\n"
               "    vec2 slope = pass.bump.x *\n"
               "        vec2(texture(bumpMap, vUv0 + vec2(d.x, 0.0)).r - texture(bumpMap, vUv0 - vec2(d.x, "
               "0.0)).r,\n"
               "             texture(bumpMap, vUv0 + vec2(0.0, d.y)).r - texture(bumpMap, vUv0 - vec2(0.0, "
               "d.y)).r) /\n"
               "        (2.0 * d);\n";
        break;
    case BumpVariant::SuppliedNormalMap:
        out << "    return tangentSpaceNormal(n, texture(bumpMap, vUv0).rgb, pass.bump.x);\n}\n\n";
        return out.str() + coatNormalFunction();
    case BumpVariant::NormalMap:
        out << "    vec2 xy = texture(bumpMap, vUv0).ra * pass.bump.x;\n"
               "    if (!(abs(xy.x) <= 1.0 && abs(xy.y) <= 1.0)) xy = vec2(0.0); // NaN or out of range\n"
               "    float z = sqrt(max(0.0, 1.0 - dot(xy, xy)));\n"
               "    vec3 t = safeNormalize(vBumpU, vec3(0.0)), b = safeNormalize(vBumpV, vec3(0.0));\n"
               "    return safeNormalize(xy.x * t + xy.y * b + z * n, n);\n}\n\n";
        return out.str() + coatNormalFunction();
    case BumpVariant::None:
        break;
    }
    out << "    if (!(abs(slope.x) < 1e30 && abs(slope.y) < 1e30)) slope = vec2(0.0); // NaN or infinite\n"
           "    return safeNormalize(n + slope.x * vBumpU - slope.y * vBumpV, n);\n}\n\n";
    return out.str() + coatNormalFunction();
}

std::string PassBuilder::chainFunction(const std::string& chain) const {
    if (chain == "main") return "chain_main";
    for (std::size_t i = 0; i < technique_.passes.size(); ++i)
        if (technique_.passes[i].name == chain) return "chain_pass" + number(static_cast<int>(i));
    throw Error("technique \"" + technique_.name + "\": no pass \"" + chain + "\"");
}

// A name as a GLSL comment holds it: any line break would end the comment, so it becomes a space.
std::string commentSafe(std::string text) {
    std::replace_if(text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
    return text;
}

// A glTF normal map's texel as a vector in the frame of the tangent (Ou made perpendicular to n) and the
// direction up the image (against Ov), x and y scaled, made unit length, as glTF viewers decode it. A back
// face with two-sided lighting turns the whole frame over, as it does the normal. Emitted before the
// shading normal, which declares it (the frame comes in vBumpU and vBumpV).
std::string PassBuilder::tangentSpaceNormalFunction() const {
    std::string text = "vec3 tangentSpaceNormal(vec3 n, vec3 texel, float scale) {\n"
                       "    vec3 c = texel * 2.0 - 1.0;\n"
                       "    vec3 t = safeNormalize(vBumpU - n * dot(n, vBumpU), vec3(0.0));\n"
                       "    if (dot(t, t) == 0.0) return n; // no usable tangent: unbumped\n"
                       "    vec3 up = cross(n, t);\n"
                       "    if (dot(up, vBumpV) > 0.0) up = -up;\n";
    if (technique_.lightModel.twoSide) text += "    if (!gl_FrontFacing) { t = -t; up = -up; }\n";
    return text + "    return safeNormalize(t * (c.x * scale) + up * (c.y * scale) + n * c.z, n);\n}\n\n";
}

// CLEARCOAT's own normal map, a texel of it decoded at the surface normal; where the technique's bump
// carries slopes rather than the tangent frame (a height variant), the coat takes the shading normal.
std::string PassBuilder::coatNormalFunction() const {
    if (!usesCoatNormal_) return "";
    const BumpVariant variant = technique_.bump.variant;
    const bool frame =
        !bumps() || variant == BumpVariant::SuppliedNormalMap || variant == BumpVariant::NormalMap;
    return "#define TEXGRAPH_CLEARCOAT\nvec3 coatNormal(vec3 texel) {\n" +
           std::string(frame ? "    return tangentSpaceNormal(surfaceNormal(), texel, 1.0);\n"
                             : "    return shadingNormal();\n") +
           "}\n\n";
}

// Per-vertex outputs after the shared varyings: from location 8 the bump terms, lit colours, texgen
// coordinates, then the UV sets 2 and 3 where a stage reads them.
std::string PassBuilder::perVertexDeclarations(const char* direction) const {
    std::ostringstream out;
    int location = 8;
    if (carriesTangentFrame()) {
        // Precomputed and differences: s (n x Ov) / |Ou x Ov| and s (n x Ou) / |Ou x Ov| (s: the uv
        // orientation, so mirrored uv bump outwards too); NormalMap: Ou and Ov, the tangent frame.
        out << "layout(location = " << location++ << ") " << direction << " vec3 vBumpU;\n";
        out << "layout(location = " << location++ << ") " << direction << " vec3 vBumpV;\n";
    }
    for (std::size_t i = 0; i < perVertexLighting_.size(); ++i) {
        out << "layout(location = " << location++ << ") " << direction << " vec4 vLit" << i << "; // "
            << primaryColorName(perVertexLighting_[i]) << "\n";
        if (technique_.lightModel.twoSide)
            out << "layout(location = " << location++ << ") " << direction << " vec4 vLitBack" << i
                << "; // the back face's\n";
    }
    for (int slot : perVertexSlots_)
        out << "layout(location = " << location++ << ") " << direction << " vec4 vTexCoord" << slot << ";\n";
    for (int set : {2, 3})
        if (readsUvSet(set))
            out << "layout(location = " << location++ << ") " << direction << " vec2 vUv" << set << ";\n";
    return out.str();
}

std::string PassBuilder::sourceValue(const CombineSource& source, const std::string& chain, int stage) {
    switch (source.kind) {
    case SourceKind::Texture:
        return "texel" + number(slotOf(chain, stage));
    case SourceKind::TextureUnit:
        return "texel" + number(slotOf(chain, source.unit));
    case SourceKind::Constant:
        return "pass.stages[" + number(slotOf(chain, stage)) + "].constant";
    case SourceKind::PrimaryColor:
        return "primary";
    case SourceKind::Previous:
        return "previous";
    }
    return "vec4(0.0)";
}

std::string PassBuilder::argument(const CombineChannel& channel, int index, bool alpha,
                                  const std::string& chain, int stage) {
    const auto i = static_cast<std::size_t>(index);
    return replaceAll(std::string(operandGlsl(channel.operands[i], alpha)), "{}",
                      sourceValue(channel.sources[i], chain, stage));
}

void PassBuilder::emitStage(std::ostringstream& out, const std::string& chain, int stage,
                            bool writesBlendSource) {
    const auto& desc = chainStages(technique_, chain)[static_cast<std::size_t>(stage)];
    const Combine combine = effectiveCombine(desc, stage);
    const auto& rgbInfo = combineFunctionInfo(combine.rgb.function);
    const auto& alphaInfo = combineFunctionInfo(combine.alpha.function);
    if (rgbInfo.readsImageLighting) usesImageLighting_ = usesShadingNormal_ = true;
    if (combine.rgb.function == CombineFunction::Clearcoat) usesCoatNormal_ = true;
    out << "    { // " << commentSafe(chain) << " stage " << stage << ": " << envModeName(desc.mode) << " "
        << combineFunctionName(combine.rgb.function) << " / " << combineFunctionName(combine.alpha.function)
        << "\n";
    for (int a = 0; a < 3; ++a)
        out << "        vec3 a" << a << " = "
            << (a < rgbInfo.arguments ? argument(combine.rgb, a, false, chain, stage) : "vec3(0.0)") << ";\n";
    const bool dot3Rgba = combine.rgb.function == CombineFunction::Dot3Rgba;
    if (dot3Rgba) // its alpha is the same dot product, at ALPHA_SCALE: keep it before the RGB scale
        out << "        float dotProduct = (" << rgbInfo.glsl << ").r;\n"
            << "        vec3 rgb = vec3(clamp(dotProduct * " << combine.rgb.scale << ".0, 0.0, 1.0));\n";
    else if (technique_.valueRange == ValueRange::Unbounded && !rgbInfo.rgbOnly) // light above 1 kept
        out << "        vec3 rgb = max((" << rgbInfo.glsl << ") * " << combine.rgb.scale << ".0, vec3(0.0));\n";
    else
        out << "        vec3 rgb = clamp((" << rgbInfo.glsl << ") * " << combine.rgb.scale
            << ".0, 0.0, 1.0);\n";
    out << "        float alpha;\n        {\n";
    for (int a = 0; a < 3; ++a)
        out << "            float a" << a << " = "
            << (a < alphaInfo.arguments && !dot3Rgba ? argument(combine.alpha, a, true, chain, stage) : "0.0")
            << ";\n";
    if (dot3Rgba)
        out << "            alpha = clamp(dotProduct * " << combine.alpha.scale
            << ".0, 0.0, 1.0); // DOT3_RGBA: the alpha function is ignored, ALPHA_SCALE is not\n";
    else if (alphaInfo.rgbOnly)
        throw Error(chain + " stages[" + number(stage) + "]: DOT3 is not an alpha function");
    else
        out << "            alpha = clamp((" << alphaInfo.glsl << ") * " << combine.alpha.scale
            << ".0, 0.0, 1.0);\n";
    out << "        }\n";
    if (!writesBlendSource) {
        out << "        previous = vec4(rgb, alpha);\n    }\n";
        return;
    }
    // A blended multi-pass stage writes the term that blending multiplies; the framebuffer holds PREVIOUS.
    const auto lowering =
        lowerStageToBlend(combine, stage, plan_.intermediate == IntermediatePrecision::Rgba8,
                          technique_.valueRange);
    if (!lowering.stage)
        throw Error("internal: stage " + number(stage) + " is not blendable: " + lowering.why);
    const auto& [blend, rgbOut, alphaOut] = *lowering.stage;
    auto channelValue = [](const BlendOutput& output, const char* whole, const char* argumentPrefix) {
        switch (output.kind) {
        case BlendOutput::Kind::WholeResult:
            return std::string(whole);
        case BlendOutput::Kind::Argument:
            return std::string(argumentPrefix) + number(output.argument);
        case BlendOutput::Kind::Nothing:
            return std::string("ZERO");
        }
        return std::string("ZERO");
    };
    std::string rgbValue = channelValue(rgbOut, "rgb", "a");
    if (rgbValue == "ZERO") rgbValue = "vec3(0.0)";
    // Alpha arguments live in the inner block: re-evaluate the one the blend needs.
    std::string alphaValue = "0.0";
    if (alphaOut.kind == BlendOutput::Kind::WholeResult)
        alphaValue = "alpha";
    else if (alphaOut.kind == BlendOutput::Kind::Argument)
        alphaValue = argument(combine.alpha, alphaOut.argument, true, chain, stage);
    else if (rgbOut.weightArgument >= 0)
        alphaValue = "a" + number(rgbOut.weightArgument) + ".r";
    out << "        blendSource = vec4(" << rgbValue << ", " << alphaValue << ");\n    }\n";
}

// A FRAMEBUFFER pass folded into this shader: what GL's pass would do to the pixel this fragment left, with
// the pass's alpha test (a reference known when the shader is made) and blend factors, clamped as a
// fixed-point framebuffer stores the blend.
void PassBuilder::emitFramebufferPass(std::ostringstream& out, const std::string& name) {
    const ExtraPass& extra = extraPass(technique_, name);
    out << "    { // FRAMEBUFFER pass " << commentSafe(name) << "\n        vec4 src = " << chainFunction(name)
        << "();\n        vec4 dst = previous;\n";
    const bool tested = extra.alphaTest.function != CompareFunction::Always;
    if (tested && extra.alphaTest.exact)
        out << "        float a = clamp(src.a, 0.0, 1.0);\n        float r = clamp(" << floatLiteral(extra.alphaTest.reference)
            << ", 0.0, 1.0);\n        if (" << compareGlsl(extra.alphaTest.function) << ") {\n";
    else if (tested)
        out << "        float a = round(clamp(src.a, 0.0, 1.0) * 255.0);\n        float r = "
            << number(
                   static_cast<int>(std::lround(std::clamp(extra.alphaTest.reference, 0.0f, 1.0f) * 255.0f)))
            << ".0;\n        if (" << compareGlsl(extra.alphaTest.function) << ") {\n";
    const auto& blending = extra.blending;
    if (!blending.enable) {
        out << "        previous = src;\n";
    } else {
        const glm::vec4 constant = glm::clamp(blending.constant, 0.0f, 1.0f);
        out << "        vec4 constant = vec4(" << formatNumber(constant.r) << ", " << formatNumber(constant.g)
            << ", " << formatNumber(constant.b) << ", " << formatNumber(constant.a) << ");\n"
            << "        vec4 blended = src * " << blendFactorInfo(blending.source).glsl << " + dst * "
            << blendFactorInfo(blending.destination).glsl << ";\n";
        if (technique_.valueRange == ValueRange::Unbounded) // a float framebuffer keeps the colour above 1
            out << "        previous = vec4(max(blended.rgb, vec3(0.0)), clamp(blended.a, 0.0, 1.0));\n";
        else
            out << "        previous = clamp(blended, 0.0, 1.0);\n";
    }
    if (tested) out << "        }\n";
    out << "    }\n";
}

void PassBuilder::emitChainFunction(std::ostringstream& out, const std::string& chain) {
    const auto& stages = chainStages(technique_, chain);
    out << "vec4 " << chainFunction(chain) << "() { // " << commentSafe(chain) << "\n    vec4 primary = "
        << primaryExpression(chainPrimary(technique_, chain))
        << ";\n    vec4 previous = primary;\n";
    for (int stage = 0; stage < static_cast<int>(stages.size()); ++stage) {
        const int slot = slotOf(chain, stage);
        out << "    vec4 texel" << slot << " = " << texelValue(slot) << ";\n";
    }
    for (int stage = 0; stage < static_cast<int>(stages.size()); ++stage)
        emitStage(out, chain, stage, false);
    out << "    return previous;\n}\n\n";
}

std::string compareGlsl(CompareFunction function) {
    switch (function) {
    case CompareFunction::Never:
        return "false";
    case CompareFunction::Less:
        return "a < r";
    case CompareFunction::Equal:
        return "a == r";
    case CompareFunction::LessOrEqual:
        return "a <= r";
    case CompareFunction::Greater:
        return "a > r";
    case CompareFunction::NotEqual:
        return "a != r";
    case CompareFunction::GreaterOrEqual:
        return "a >= r";
    case CompareFunction::Always:
        return "true";
    }
    return "true";
}

// The vertex shader's includes, and the evaluation shader's, which ends with the vertex shader's work.
constexpr const char* kVertexStageIncludes =
    "#include \"include/technique_interface.glsl\"\n#include \"include/texgen.glsl\"\n"
    "#include \"include/technique_lighting.glsl\"\n#include \"include/bump_terms.glsl\"\n"
    "#include \"include/environment.glsl\"\n\n";

constexpr ControlPointAttribute kControlPointAttributes[] = {
    {"vec3", "Position"}, {"vec3", "Normal"}, {"vec2", "Uv0"}, {"vec2", "Uv1"},
    {"vec4", "Color"},    {"vec3", "DpDu"},   {"vec3", "DpDv"}};

// The mesh's attributes the pass reads: the base ones, and UV2 and UV3 where a stage reads them.
std::vector<ControlPointAttribute> PassBuilder::controlPoints() const {
    std::vector<ControlPointAttribute> attributes(std::begin(kControlPointAttributes),
                                                  std::end(kControlPointAttributes));
    if (readsUvSet(2)) attributes.push_back({"vec2", "Uv2"});
    if (readsUvSet(3)) attributes.push_back({"vec2", "Uv3"});
    return attributes;
}

// The declarations of every control-point attribute as `prefix`Name (arrays where `array`).
std::string PassBuilder::controlPointDeclarations(const char* direction, const char* prefix,
                                                  bool array) const {
    std::ostringstream out;
    int location = 0;
    for (const auto& attribute : controlPoints())
        out << "layout(location = " << location++ << ") " << direction << " " << attribute.type << " "
            << prefix << attribute.name << (array ? "[]" : "") << ";\n";
    return out.str();
}

// Whether a stage of the pass reads UV set `set` (as its source, or under texgen per coordinate).
bool PassBuilder::readsUvSet(int set) const {
    for (const auto& [chain, stage] : slots_)
        if (uvSetOf(chainStages(technique_, chain)[static_cast<std::size_t>(stage)].texCoord.source) == set)
            return true;
    return false;
}

constexpr const char* kVaryings = R"(layout(location = 0) VARYING vec3 vWorldPosition;
layout(location = 1) VARYING vec3 vWorldNormal;
layout(location = 2) VARYING vec3 vEyePosition;
layout(location = 3) VARYING vec3 vEyeNormal;
layout(location = 4) VARYING vec3 vObjectPosition;
layout(location = 5) VARYING vec2 vUv0;
layout(location = 6) VARYING vec2 vUv1;
layout(location = 7) VARYING vec4 vColor;
)";

std::string PassBuilder::vertexShader() const {
    std::ostringstream out;
    out << "#version 460\n// Generated: " << commentSafe(pass_.name) << " of technique \""
        << commentSafe(technique_.name) << "\"\n"
        << kVertexStageIncludes
        << "layout(location = 0) in vec3 inPosition;\nlayout(location = 1) in vec3 inNormal;\n"
        << "layout(location = 3) in vec2 inUv0;\nlayout(location = 4) in vec2 inUv1;\n"
        << "layout(location = 5) in vec4 inColor;\n"
        << (carriesTangentFrame() || tessellates()
                ? "layout(location = 6) in vec3 inDpDu;\nlayout(location = 7) in vec3 inDpDv;\n"
                : "")
        << (readsUvSet(2) ? "layout(location = 8) in vec2 inUv2;\n" : "")
        << (readsUvSet(3) ? "layout(location = 9) in vec2 inUv3;\n" : "") << "\n";
    if (tessellates()) {
        // The mesh's own vertices are the patches' control points; the evaluation shader does the rest.
        out << controlPointDeclarations("out", "cp", false) << "\nvoid main() {\n";
        for (const auto& attribute : controlPoints())
            out << "    cp" << attribute.name << " = in" << attribute.name << ";\n";
        out << "}\n";
        return out.str();
    }
    out << replaceAll(kVaryings, "VARYING", "out");
    out << perVertexDeclarations("out");
    out << vertexBody();
    return out.str();
}

// The work of a vertex on the inputs inPosition .. inDpDv, ending with gl_Position: the vertex shader's
// main, or, when the pass tessellates, the end of the evaluation shader's.
std::string PassBuilder::vertexBody() const {
    std::ostringstream out;
    // Every pass of a technique computes gl_Position with the same expression, and invariant makes the
    // compiler keep it bit-identical, which depth EQUAL in later passes relies on.
    out << "invariant gl_Position;\n\nvoid main() {\n"
        << (tessellates() ? tessellatedInputs() : "")
        << "    vec4 world = draw.model * vec4(inPosition, 1.0);\n"
        << "    vWorldPosition = world.xyz;\n"
        << "    vWorldNormal = transpose(inverse(mat3(draw.model))) * inNormal;\n"
        << "    vEyePosition = (frame.view * world).xyz;\n"
        << "    vEyeNormal = mat3(frame.view) * vWorldNormal;\n"
        << "    vObjectPosition = inPosition;\n    vUv0 = inUv0;\n    vUv1 = inUv1;\n    vColor = inColor;\n"
        << (readsUvSet(2) ? "    vUv2 = inUv2;\n" : "") << (readsUvSet(3) ? "    vUv3 = inUv3;\n" : "");
    for (std::size_t i = 0; i < perVertexLighting_.size(); ++i) {
        const std::string arguments =
            lightingWeights(perVertexLighting_[i]) + ", " + diffuseColorOf(technique_) + ");\n";
        out << "    vLit" << i << " = litColor(vWorldPosition, vWorldNormal, " << arguments;
        if (technique_.lightModel.twoSide)
            out << "    vLitBack" << i << " = litColor(vWorldPosition, -vWorldNormal, " << arguments;
    }
    for (int slot : perVertexSlots_) {
        const auto& [chain, stage] = slots_[static_cast<std::size_t>(slot)];
        const auto& texCoord = chainStages(technique_, chain)[static_cast<std::size_t>(stage)].texCoord;
        const std::string value = coordinateExpression(texCoord, "pass.stages[" + number(slot) + "].planes");
        out << "    vTexCoord" << slot << " = " << value << ";\n";
    }
    if (bumps()) {
        out << "    vec3 worldDu = mat3(draw.model) * inDpDu, worldDv = mat3(draw.model) * inDpDv;\n";
        if (technique_.bump.variant == BumpVariant::NormalMap ||
            technique_.bump.variant == BumpVariant::SuppliedNormalMap)
            out << "    vBumpU = worldDu;\n    vBumpV = worldDv;\n";
        else
            out << "    float nn = dot(vWorldNormal, vWorldNormal);\n"
                   "    vec3 n = nn > 1e-30 ? vWorldNormal * inversesqrt(nn) : vec3(0.0);\n"
                   "    bumpGeometryTerms(n, worldDu, worldDv, vBumpU, vBumpV);\n";
    } else if (usesCoatNormal_) { // the tangent frame for the coat's normal map
        out << "    vBumpU = mat3(draw.model) * inDpDu;\n    vBumpV = mat3(draw.model) * inDpDv;\n";
    }
    out << "    gl_Position = frame.viewProjection * world;\n}\n";
    return out.str();
}

// Uniform levels on every edge and inside: a shared edge gets the same level from both triangles, so the
// tessellated surface has no cracks.
std::string PassBuilder::tessControlShader() const {
    std::ostringstream out;
    out << "#version 460\n// Generated: " << commentSafe(pass_.name) << " of technique \""
        << commentSafe(technique_.name) << "\"\n"
        << "#include \"include/technique_interface.glsl\"\n\nlayout(vertices = 3) out;\n";
    out << controlPointDeclarations("in", "cp", true) << controlPointDeclarations("out", "tc", true)
        << "\nvoid main() {\n";
    for (const auto& attribute : controlPoints())
        out << "    tc" << attribute.name << "[gl_InvocationID] = cp" << attribute.name
            << "[gl_InvocationID];\n";
    out << "    if (gl_InvocationID == 0) {\n        float level = pass.displacement.y;\n"
           "        gl_TessLevelOuter[0] = level;\n        gl_TessLevelOuter[1] = level;\n"
           "        gl_TessLevelOuter[2] = level;\n        gl_TessLevelInner[0] = level;\n    }\n}\n";
    return out.str();
}

// Inputs for vertexBody(): the control points interpolated at gl_TessCoord, then moved along the normal by
// scale x height, with the normal recomputed from the height's slopes (the bump-mapping formula, now for
// geometry that really moved).
std::string PassBuilder::tessellatedInputs() const {
    std::ostringstream out;
    out << "    vec3 w = gl_TessCoord;\n";
    for (const auto& attribute : controlPoints())
        out << "    " << attribute.type << " in" << attribute.name << " = w.x * tc" << attribute.name
            << "[0] + w.y * tc" << attribute.name << "[1] + w.z * tc" << attribute.name << "[2];\n";
    out << R"(    float scale = pass.displacement.x;
    vec3 baseNormal = inNormal;
    float nn = dot(baseNormal, baseNormal);
    if (nn > 1e-30 && nn < 1e30) {
        vec3 n = baseNormal * inversesqrt(nn);
        float height = textureLod(displacementMap, inUv0, 0.0).r;
        if (abs(height) < 1e30) inPosition += scale * height * n; // NaN: the point stays
        vec2 d = 1.0 / vec2(textureSize(displacementMap, 0));
        vec2 slope = vec2(textureLod(displacementMap, inUv0 + vec2(d.x, 0.0), 0.0).r -
                              textureLod(displacementMap, inUv0 - vec2(d.x, 0.0), 0.0).r,
                          textureLod(displacementMap, inUv0 + vec2(0.0, d.y), 0.0).r -
                              textureLod(displacementMap, inUv0 - vec2(0.0, d.y), 0.0).r) / (2.0 * d);
        if (!(abs(slope.x) < 1e30 && abs(slope.y) < 1e30)) slope = vec2(0.0);
        vec3 termU, termV;
        bumpGeometryTerms(n, inDpDu, inDpDv, termU, termV);
        inNormal = n + scale * (slope.x * termU - slope.y * termV);
    }
)";
    return out.str();
}

std::string PassBuilder::tessEvaluationShader() const {
    std::ostringstream out;
    out << "#version 460\n// Generated: " << commentSafe(pass_.name) << " of technique \""
        << commentSafe(technique_.name) << "\"\n"
        << kVertexStageIncludes << "layout(triangles, equal_spacing, cw) in;\n";
    out << controlPointDeclarations("in", "tc", true);
    out << "layout(set = 0, binding = " << displacementBinding() << ") uniform sampler2D displacementMap;\n\n"
        << replaceAll(kVaryings, "VARYING", "out") << perVertexDeclarations("out") << vertexBody();
    return out.str();
}

std::string PassBuilder::fragmentShader() {
    const auto& program = pass_.program;
    std::ostringstream body;
    for (const auto& chain : inlineChains_)
        emitChainFunction(body, chain);

    std::ostringstream main;
    main << "void main() {\n";
    if (program.readsAccumulationOnly) {
        const int index = static_cast<int>(reads_.size());
        reads_.push_back(planTarget(PlanTarget::Kind::Accumulation));
        main << "    vec4 previous = texelFetch(targetRead" << index << ", ivec2(gl_FragCoord.xy), 0);\n";
    } else {
        main << "    vec4 primary = " << primaryExpression(chainPrimary(technique_, program.chain)) << ";\n";
        if (program.start == PassProgram::Start::ReadAccumulation) {
            const int index = static_cast<int>(reads_.size());
            reads_.push_back(pass_.reads.empty() ? planTarget(PlanTarget::Kind::Accumulation) : pass_.reads.back());
            main << "    vec4 previous = texelFetch(targetRead" << index << ", ivec2(gl_FragCoord.xy), 0);\n";
        } else {
            main << "    vec4 previous = primary;\n";
        }
        if (program.writesBlendSource) main << "    vec4 blendSource = vec4(0.0);\n";
        std::vector<int> textured;
        for (int stage : program.stages)
            textured.push_back(slotOf(program.chain, stage));
        for (std::size_t s = 0; s < slots_.size(); ++s)
            if (slots_[s].chain == program.chain) {
                const int slot = static_cast<int>(s);
                main << "    vec4 texel" << slot << " = " << texelValue(slot) << ";\n";
            }
        for (int stage : program.stages)
            emitStage(main, program.chain, stage, program.writesBlendSource);
        if (program.writesBlendSource) main << "    previous = blendSource;\n";
    }
    const AlphaTest& alphaTest = chainAlphaTest(technique_, program.chain);
    if (program.alphaTest && pass_.alphaToCoverage && alphaTest.sharpenCoverage)
        // The antialiased alpha test: alpha's distance past the reference in pixels (fwidth is its change
        // across one), so the samples covered are the share of the pixel beyond the edge.
        main << "    previous.a = clamp((previous.a - pass.alphaTest.x) / max(fwidth(previous.a), 1.0 / "
                "1024.0) + "
                "0.5, 0.0, 1.0);\n";
    else if (program.alphaTest && alphaTest.function != CompareFunction::Always && alphaTest.exact)
        main << "    {\n        float a = clamp(" << (program.alphaTestsWholeChain ? "chain_main().a" : "previous.a")
             << ", 0.0, 1.0);\n        float r = clamp(pass.alphaTest.x, 0.0, 1.0);\n        if (!("
             << compareGlsl(alphaTest.function) << ")) discard;\n    }\n";
    else if (program.alphaTest && alphaTest.function != CompareFunction::Always)
        // Compared in 8-bit steps, as GL compares at the framebuffer's fixed-point alpha precision (and as
        // the reference does): EQUAL then means the same stored alpha whatever the intermediate held.
        main << "    {\n        float a = round(clamp("
             << (program.alphaTestsWholeChain ? "chain_main().a" : "previous.a")
             << ", 0.0, 1.0) * 255.0);\n"
                "        float r = round(clamp(pass.alphaTest.x, 0.0, 1.0) * 255.0);\n        if (!("
             << compareGlsl(alphaTest.function) << ")) discard;\n    }\n";
    for (const auto& name : program.framebufferPasses)
        emitFramebufferPass(main, name);
    main << "    outColor = previous;\n}\n";

    std::ostringstream out;
    out << "#version 460\n// Generated: " << commentSafe(pass_.name) << " of technique \""
        << commentSafe(technique_.name) << "\"\n"
        << "#include \"include/technique_interface.glsl\"\n#include \"include/texgen.glsl\"\n"
        << "#include \"include/technique_lighting.glsl\"\n#include \"include/environment.glsl\"\n\n"
        << replaceAll(kVaryings, "VARYING", "in");
    out << perVertexDeclarations("in");
    for (std::size_t unit = 0; unit < unitSlots_.size(); ++unit) {
        const auto& [chain, stage] = slots_[static_cast<std::size_t>(unitSlots_[unit])];
        const bool cube =
            samplesCube(technique_, chainStages(technique_, chain)[static_cast<std::size_t>(stage)].texture);
        out << "layout(set = 0, binding = " << kFirstUnitBinding + static_cast<int>(unit) << ") uniform "
            << (cube ? "samplerCube" : "sampler2D") << " textureUnit" << unit << ";\n";
    }
    for (std::size_t read = 0; read < reads_.size(); ++read)
        out << "layout(set = 0, binding = " << kFirstUnitBinding + static_cast<int>(unitSlots_.size() + read)
            << ") uniform sampler2D targetRead" << read << "; // "
            << commentSafe(std::string(targetName(plan_.targets.at(reads_[read]))))
            << "\n";
    if (bumps())
        out << "layout(set = 0, binding = "
            << kFirstUnitBinding + static_cast<int>(unitSlots_.size() + reads_.size())
            << ") uniform sampler2D bumpMap;\n";
    out << "layout(location = 0) out vec4 outColor;\n\n"
        << "vec4 sampleUnit(sampler2D unit, vec4 coordinate) {\n    return texture(unit, coordinate.xy / "
           "coordinate.w);\n}\n\n"
        << "vec4 sampleLatLongUnit(sampler2D unit, vec4 coordinate) {\n    vec2 st = coordinate.xy / "
           "coordinate.w;\n    return textureGrad(unit, st, latLongGradients(st, dFdx(st)), "
           "latLongGradients(st, dFdy(st)));\n}\n\n";
    if (usesCubeUnits_)
        // A cube map is indexed by the direction (s, t, r); q only scales it (the GL specification).
        out << "vec4 sampleCubeUnit(samplerCube unit, vec4 coordinate) {\n    return texture(unit, "
               "coordinate.xyz);\n}\n\n";
    if (usesShadingNormal_) out << shadingNormalFunctions();
    if (usesImageLighting_)
        out << "layout(set = 0, binding = " << imageLightingBinding()
            << ") uniform samplerCube imageLightingPrefiltered;\n"
            << "layout(set = 0, binding = " << imageLightingBinding() + 1
            << ") uniform sampler2D imageLightingAlbedo;\n"
            << (technique_.lightModel.punctualLights ? "#define TEXGRAPH_PUNCTUAL_LIGHTS\n" : "")
            << "#include \"include/technique_image_lighting.glsl\"\n\n";
    out << body.str() << main.str();
    return out.str();
}

GeneratedPass PassBuilder::build() {
    const auto& program = pass_.program;
    if (!program.readsAccumulationOnly) collectSlots(program.chain, program.stages, program.fusesExtraPasses);
    if (program.alphaTestsWholeChain) { // the chain evaluated as a function, for its alpha
        std::vector<int> all(technique_.stages.size());
        for (std::size_t i = 0; i < all.size(); ++i)
            all[i] = static_cast<int>(i);
        collectSlots("main", all, program.fusesExtraPasses);
        inlineChains_.push_back("main");
    }
    for (const auto& name : program.framebufferPasses) {
        const auto& stages = extraPass(technique_, name).stages;
        std::vector<int> all(stages.size());
        for (std::size_t i = 0; i < all.size(); ++i)
            all[i] = static_cast<int>(i);
        collectSlots(name, all, true);
        inlineChains_.push_back(name);
    }
    // The fragment shader is written first: writing it settles the units and reads, which declarations list.
    std::string fragment = fragmentShader();
    GeneratedPass generated{.vertexSource = vertexShader(),
                            .fragmentSource = std::move(fragment),
                            .slots = slots_,
                            .unitSlots = unitSlots_,
                            .reads = reads_,
                            .identityMatrixSlots = identityMatrixSlots_,
                            .readsBumpMap = bumps(),
                            .tessControlSource = tessellates() ? tessControlShader() : std::string(),
                            .tessEvaluationSource = tessellates() ? tessEvaluationShader() : std::string(),
                            .readsDisplacementMap = tessellates(),
                            .readsImageLighting = usesImageLighting_,
                            .vertexLocations = {0, 1, 3, 4, 5},
                            .key = {}};
    if (carriesTangentFrame() || tessellates())
        generated.vertexLocations.insert(generated.vertexLocations.end(), {6, 7});
    for (std::uint32_t set : {2u, 3u})
        if (readsUvSet(static_cast<int>(set))) generated.vertexLocations.push_back(6 + set); // 8, 9
    // The code alone: the first comment names the technique (for messages), and techniques that differ in
    // name and values only share one variant (a glTF scene's materials, 24 techniques of one shape in
    // SpecularTest).
    const auto code = [](const std::string& source) {
        const auto line = source.find("// Generated: ");
        return line == std::string::npos ? source : source.substr(0, line) + source.substr(source.find('\n', line));
    };
    generated.key = code(generated.vertexSource) + "\n----\n" + code(generated.tessControlSource) + "\n----\n" +
                    code(generated.tessEvaluationSource) + "\n----\n" + code(generated.fragmentSource);
    return generated;
}

} // namespace

GeneratedPass generatePass(const Technique& technique, const Plan& plan, const PlanPass& pass) {
    return PassBuilder(technique, plan, pass).build();
}

} // namespace texgraph
