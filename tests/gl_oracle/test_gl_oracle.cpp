// texgraph against OpenGL itself: each case is drawn by the engine (MULTITEXTURE; MULTIPASS through RGBA32F,
// RGBA16F and RGBA8) and by OSMesa's fixed-function pipeline from the same geometry, camera and texels, and
// compared in RGBA8. Bounds are in 1/255: 1 where both compute the same exact values and only the final
// rounding may differ; more where the comment on the group says why. Each case's name starts with its group.
#include "gl_oracle.hpp"
#include "gpu_test.hpp"
#include "oracle_compare.hpp"
#include "technique_check.hpp"
#include "texgraph/error.hpp"
#include "texgraph/technique_names.hpp"

#include "run_program.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <map>
#include <string>
#include <vector>

namespace texgraph::testing {
namespace {

class GlOracle : public GpuTest {
protected:
    void SetUp() override {
        if (!glOracleAvailable()) {
            skipped_ = true;
            GTEST_SKIP() << kGlOracleMissing;
        }
        GpuTest::SetUp();
    }
    void TearDown() override {
        if (!skipped_) GpuTest::TearDown();
    }

private:
    bool skipped_ = false;
};

enum class SceneKind { Quad, QuadWrapped, QuadMinified, Sphere, Torus };

struct OracleCase {
    std::string name; // group_detail: letters, digits and underscores only (a gtest parameter name)
    std::function<Technique()> make;
    SceneKind scene = SceneKind::Quad;
    OracleBounds bounds;
    glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f};
    std::function<void(MeshData&)> prepareMesh; // e.g. vertex colours
    bool varies = true;                         // false where the image is one colour by design
};

OracleScene sceneFor(const OracleCase& c) {
    OracleScene scene;
    switch (c.scene) {
    case SceneKind::Quad:
        scene = quadScene({.size = 32});
        break;
    case SceneKind::QuadWrapped:
        scene = quadScene({.uvMin = {-1.0f, -1.0f}, .uvMax = {2.0f, 2.0f}, .size = 48});
        break;
    case SceneKind::QuadMinified:
        scene = quadScene({.uvMin = {0.0f, 0.0f}, .uvMax = {5.0f, 3.0f}, .size = 48});
        break;
    case SceneKind::Sphere:
        scene = sphereScene();
        break;
    case SceneKind::Torus:
        scene = torusScene();
        break;
    }
    scene.clearColor = c.clearColor;
    if (c.prepareMesh) c.prepareMesh(scene.mesh);
    return scene;
}

// Parameters print as their names in gtest's messages.
void PrintTo(const OracleCase& c, std::ostream* out) {
    *out << c.name;
}

class Compare : public GlOracle, public ::testing::WithParamInterface<OracleCase> {};

TEST_P(Compare, TexgraphMatchesOpenGl) {
    const OracleCase& c = GetParam();
    expectEngineMatchesGl(engine(), c.name, c.make(), sceneFor(c), c.bounds, c.varies);
}

std::string caseName(const ::testing::TestParamInfo<OracleCase>& info) {
    return info.param.name;
}

// ---- Building blocks ----------------------------------------------------------------------------------
constexpr CombineSource kTexture{SourceKind::Texture}, kPrevious{SourceKind::Previous},
    kConstant{SourceKind::Constant}, kPrimary{SourceKind::PrimaryColor};
constexpr CombineSource unit(int n) {
    return {SourceKind::TextureUnit, n};
}

const glm::vec4 kDiffuse{0.7f, 0.5f, 0.3f, 0.6f};

Stage textured(TextureSource texture, SamplerDesc sampler = SamplerDesc::nearest()) {
    Stage stage;
    stage.texture = std::move(texture);
    stage.sampler = sampler;
    return stage;
}

// Two texel colours whose channels all differ, with alphas 0.8 and 0.4 (exact in 8 bits: 204, 102).
TextureSource twoColours(BaseFormat format, int cells = 4) {
    return checkerSource(8, cells, {0.9f, 0.2f, 0.6f, 0.8f}, {0.3f, 0.75f, 0.4f, 0.4f}, format);
}

std::string identifier(std::string_view name) {
    std::string id;
    for (char c : name)
        id += (c == '-' || c == ' ') ? '_' : c;
    return id;
}

// ---- Env modes x base formats ---------------------------------------------------------------------------
// Nearest texels and a constant primary: both compute the same products of 8-bit values, so only the final
// rounding differs (1/255).
std::vector<OracleCase> envModeCases() {
    std::vector<OracleCase> cases;
    for (EnvMode mode : {EnvMode::Replace, EnvMode::Modulate, EnvMode::Decal, EnvMode::Blend, EnvMode::Add})
        for (BaseFormat format : {BaseFormat::Alpha, BaseFormat::Luminance, BaseFormat::LuminanceAlpha,
                                  BaseFormat::Intensity, BaseFormat::Rgb, BaseFormat::Rgba}) {
            // GL leaves DECAL undefined on these (the oracle refuses them; OracleRefuses checks that).
            if (mode == EnvMode::Decal && format != BaseFormat::Rgb && format != BaseFormat::Rgba) continue;
            cases.push_back({.name = "EnvMode_" + identifier(envModeName(mode)) + "_" +
                                     identifier(baseFormatInfo(format).name),
                             .make = [mode, format] {
                                 Technique t;
                                 t.name = "env";
                                 t.material.diffuse = kDiffuse;
                                 Stage s = textured(twoColours(format));
                                 s.mode = mode;
                                 s.constant = {0.25f, 0.5f, 0.75f, 0.3f};
                                 t.stages = {s};
                                 return t;
                             }});
        }
    return cases;
}

// ---- COMBINE: every function x scale x two operand sets, every source kind -----------------------------
// The three stages of test_combine.cpp: stage 1 applies the function to (TEXTURE, PREVIOUS, CONSTANT), stage
// 2 to (TEXTURE0, PRIMARY_COLOR, TEXTURE). Exact arithmetic on 8-bit values; 1/255 for the last rounding, and
// one step more through RGBA8 intermediates for each stored stage after the first (the engine rounds each
// stage to 8 bits where GL keeps it in float).
Technique combineTechnique(CombineFunction f, int rgbScale, int alphaScale,
                           std::array<Operand, 3> rgbOperands) {
    Technique technique;
    technique.name = "combine";
    technique.material.diffuse = kDiffuse;
    Stage first = textured(checkerSource(8, 2, {0.9f, 0.2f, 0.6f, 0.8f}, {0.3f, 0.8f, 0.4f, 0.35f}));
    const bool dot3 = f == CombineFunction::Dot3Rgb || f == CombineFunction::Dot3Rgba;
    const CombineFunction alphaFunction = dot3 ? CombineFunction::Modulate : f;
    Stage second = textured(checkerSource(8, 4, {0.6f, 0.1f, 0.95f, 0.7f}, {0.15f, 0.55f, 0.35f, 0.2f}));
    second.mode = EnvMode::Combine;
    second.constant = {0.25f, 0.5f, 0.75f, 0.4f};
    second.combine.rgb = {.function = f,
                          .sources = {kTexture, kPrevious, kConstant},
                          .operands = rgbOperands,
                          .scale = rgbScale};
    second.combine.alpha = {.function = alphaFunction,
                            .sources = {kTexture, kPrevious, kConstant},
                            .operands = {Operand::OneMinusSrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha},
                            .scale = alphaScale};
    Stage third = textured(checkerSource(8, 1, {0.45f, 0.65f, 0.85f, 0.55f}, {0.45f, 0.65f, 0.85f, 0.55f}));
    third.mode = EnvMode::Combine;
    // After a DOT3 stage a second DOT3 would flatten the image (the dot of near-constant vectors): the last
    // stage then modulates the DOT3 result by TEXTURE0, so that the DOT3 stage's values show.
    third.combine.rgb = {.function = dot3 ? CombineFunction::Modulate : f,
                         .sources = dot3 ? std::array{kPrevious, unit(0), kTexture}
                                         : std::array{unit(0), kPrimary, kTexture},
                         .operands = {rgbOperands[2], rgbOperands[0], rgbOperands[1]},
                         .scale = 1};
    third.combine.alpha = {.function = alphaFunction,
                           .sources = {kPrevious, kPrimary, unit(0)},
                           .operands = {Operand::SrcAlpha, Operand::OneMinusSrcAlpha, Operand::SrcAlpha}};
    technique.stages = {first, second, third};
    return technique;
}

const OracleBounds kThreeStageExact{.multitexture = 1, .multipass32 = 1, .multipass16 = 1, .multipass8 = 3};

std::vector<OracleCase> combineCases() {
    std::vector<OracleCase> cases;
    for (CombineFunction f : {CombineFunction::Replace, CombineFunction::Modulate, CombineFunction::Add,
                              CombineFunction::AddSigned, CombineFunction::Interpolate,
                              CombineFunction::Subtract, CombineFunction::Dot3Rgb, CombineFunction::Dot3Rgba})
        for (int scale : {1, 2, 4})
            for (int operandSet : {0, 1}) {
                const auto operands =
                    operandSet == 0
                        ? std::array{Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha}
                        : std::array{Operand::OneMinusSrcColor, Operand::SrcAlpha, Operand::OneMinusSrcAlpha};
                cases.push_back({.name = "Combine_" + identifier(combineFunctionName(f)) + "_x" +
                                         std::to_string(scale) +
                                         (operandSet == 0 ? "_plain" : "_complements"),
                                 .make = [=] { return combineTechnique(f, scale, scale, operands); },
                                 .bounds = kThreeStageExact});
            }
    // Known disagreement 1: GL scales DOT3_RGBA's alpha by ALPHA_SCALE (ARB_texture_env_dot3); texgraph
    // copies the RGB-scaled value. Expected to fail until the engine follows GL.
    for (auto [rgbScale, alphaScale] : {std::pair{1, 4}, std::pair{4, 1}})
        cases.push_back(
            {.name =
                 "Dot3Rgba_rgbScale" + std::to_string(rgbScale) + "_alphaScale" + std::to_string(alphaScale),
             .make =
                 [=] {
                     return combineTechnique(CombineFunction::Dot3Rgba, rgbScale, alphaScale,
                                             {Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha});
                 },
             .bounds = kThreeStageExact});
    return cases;
}

// ---- The crossbar with four units: stages reading later and earlier units, CONSTANT in every argument ----
std::vector<OracleCase> crossbarCases() {
    auto fourUnits = [](int variant) {
        Technique t;
        t.name = "crossbar";
        t.material.diffuse = kDiffuse;
        std::vector<Stage> stages;
        const glm::vec4 colours[4][2] = {{{0.9f, 0.1f, 0.3f, 0.9f}, {0.2f, 0.6f, 0.8f, 0.3f}},
                                         {{0.5f, 0.9f, 0.2f, 0.6f}, {0.1f, 0.3f, 0.7f, 0.8f}},
                                         {{0.7f, 0.7f, 0.1f, 0.2f}, {0.3f, 0.1f, 0.9f, 0.7f}},
                                         {{0.4f, 0.2f, 0.6f, 0.5f}, {0.8f, 0.5f, 0.3f, 0.9f}}};
        for (int i = 0; i < 4; ++i) {
            Stage s = textured(checkerSource(8, 1 << (i % 3 + 1), colours[i][0], colours[i][1]));
            s.mode = EnvMode::Combine;
            s.constant = {0.2f * i + 0.1f, 0.6f - 0.1f * i, 0.5f, 0.25f * i + 0.2f};
            stages.push_back(s);
        }
        // Stage 0 reads unit 3 (a later unit), stage 1 interpolates unit 0 and unit 2 by CONSTANT, stage 2
        // subtracts, stage 3 adds the primary colour signed.
        stages[0].combine.rgb = {.function = CombineFunction::Modulate,
                                 .sources = {unit(3), kPrimary, kConstant}};
        stages[0].combine.alpha = {.function = CombineFunction::Modulate,
                                   .sources = {unit(3), kPrimary, kConstant},
                                   .operands = {Operand::SrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha}};
        stages[1].combine.rgb = {.function = CombineFunction::Interpolate,
                                 .sources = {unit(0), unit(2), kConstant},
                                 .operands = {Operand::SrcColor, Operand::OneMinusSrcColor,
                                              variant == 0 ? Operand::SrcColor : Operand::SrcAlpha}};
        stages[1].combine.alpha = {
            .function = CombineFunction::Interpolate,
            .sources = {unit(0), unit(2), kConstant},
            .operands = {Operand::SrcAlpha, Operand::OneMinusSrcAlpha, Operand::SrcAlpha}};
        stages[2].combine.rgb = {.function = CombineFunction::Subtract,
                                 .sources = {kPrevious, unit(1), kConstant},
                                 .operands = {Operand::SrcColor, Operand::SrcAlpha, Operand::SrcAlpha},
                                 .scale = 2};
        stages[2].combine.alpha = {
            .function = CombineFunction::Add,
            .sources = {kPrevious, unit(3), kConstant},
            .operands = {Operand::SrcAlpha, Operand::OneMinusSrcAlpha, Operand::SrcAlpha}};
        stages[3].combine.rgb = {.function = CombineFunction::AddSigned,
                                 .sources = {kPrevious, variant == 0 ? kPrimary : kConstant, kTexture},
                                 .scale = variant == 0 ? 1 : 2};
        stages[3].combine.alpha = {
            .function = CombineFunction::Replace,
            .sources = {kConstant, kPrevious, kTexture},
            .operands = {Operand::OneMinusSrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha}};
        t.stages = stages;
        return t;
    };
    const OracleBounds fourStageExact{.multitexture = 1, .multipass32 = 1, .multipass16 = 1, .multipass8 = 4};
    return {{.name = "Crossbar_FourUnits_a", .make = [=] { return fourUnits(0); }, .bounds = fourStageExact},
            {.name = "Crossbar_FourUnits_b", .make = [=] { return fourUnits(1); }, .bounds = fourStageExact}};
}

// ---- Multi-texture chains of three and four units with env modes ---------------------------------------
// Bilinear filtering of 8-bit texels: lavapipe and OSMesa (both llvmpipe) filter with the same code, so the
// bound stays at the rounding steps (2/255 with a margin for a weight rounded differently).
std::vector<OracleCase> multiTextureCases() {
    auto chain = [](std::vector<EnvMode> modes, BaseFormat lastFormat) {
        Technique t;
        t.name = "chain";
        t.material.diffuse = kDiffuse;
        for (std::size_t i = 0; i < modes.size(); ++i) {
            const BaseFormat format = i + 1 == modes.size() ? lastFormat : BaseFormat::Rgba;
            Stage s =
                textured(checkerSource(8, 2 + 2 * static_cast<int>(i), {0.9f, 0.6f - 0.1f * i, 0.3f, 0.7f},
                                       {0.2f, 0.4f, 0.8f - 0.2f * i, 0.3f}, format),
                         SamplerDesc::bilinear());
            s.mode = modes[i];
            s.constant = {0.3f, 0.6f, 0.9f, 0.5f};
            t.stages.push_back(s);
        }
        return t;
    };
    const OracleBounds filtered{.multitexture = 2, .multipass32 = 2, .multipass16 = 2, .multipass8 = 4};
    return {{.name = "MultiTexture_ModulateAddBlend",
             .make =
                 [=] {
                     return chain({EnvMode::Modulate, EnvMode::Add, EnvMode::Blend}, BaseFormat::Luminance);
                 },
             .bounds = filtered},
            {.name = "MultiTexture_ReplaceDecalModulateAdd",
             .make =
                 [=] {
                     return chain({EnvMode::Replace, EnvMode::Decal, EnvMode::Modulate, EnvMode::Add},
                                  BaseFormat::Intensity);
                 },
             .bounds = filtered},
            {.name = "MultiTexture_BlendModulateReplace",
             .make =
                 [=] {
                     return chain({EnvMode::Blend, EnvMode::Modulate, EnvMode::Replace}, BaseFormat::Alpha);
                 },
             .bounds = filtered}};
}

// ---- Wrap modes x base formats x border colours ----------------------------------------------------------
// uv from -1 to 2, bilinear, REPLACE (so the texel, or the border, shows). Same filtering code on both
// sides: 2/255.
std::vector<OracleCase> wrapCases() {
    std::vector<OracleCase> cases;
    const std::array<std::array<float, 4>, 3> borders{std::array{0.0f, 0.0f, 0.0f, 0.0f},
                                                      std::array{1.0f, 0.5f, 0.25f, 1.0f},
                                                      std::array{0.2f, 0.9f, 0.6f, 0.4f}};
    for (Wrap wrap : {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder})
        for (BaseFormat format : {BaseFormat::Alpha, BaseFormat::Luminance, BaseFormat::LuminanceAlpha,
                                  BaseFormat::Intensity, BaseFormat::Rgb, BaseFormat::Rgba})
            for (std::size_t border = 0; border < (wrap == Wrap::ClampToBorder ? borders.size() : 1);
                 ++border) {
                // Known disagreement 2: texgraph's border alpha on ALPHA and LUMINANCE_ALPHA textures is
                // wrong (expected to fail until fixed).
                std::string name =
                    "Wrap_" + identifier(wrapName(wrap)) + "_" + identifier(baseFormatInfo(format).name);
                if (wrap == Wrap::ClampToBorder) name += "_border" + std::to_string(border);
                cases.push_back(
                    {.name = name,
                     .make =
                         [=] {
                             Technique t;
                             t.name = "wrap";
                             t.material.diffuse = kDiffuse;
                             SamplerDesc sampler = SamplerDesc::bilinear(wrap);
                             sampler.borderColor = borders[border];
                             Stage s = textured(twoColours(format, 2), sampler);
                             s.mode = EnvMode::Replace;
                             t.stages = {s};
                             return t;
                         },
                     .scene = SceneKind::QuadWrapped,
                     .bounds = {.multitexture = 2, .multipass32 = 2, .multipass16 = 2, .multipass8 = 2}});
            }
    return cases;
}

// ---- Filters and mip levels ------------------------------------------------------------------------------
// The engine's own mip chain is uploaded level by level, and both sides run llvmpipe's sampler: within 2/255.
// sRGB textures are decoded before filtering on both sides (GL_SRGB8_ALPHA8, GL_SLUMINANCE8).
std::vector<OracleCase> filterCases() {
    std::vector<OracleCase> cases;
    struct Filtering {
        const char* name;
        SamplerDesc sampler;
        SceneKind scene;
    };
    SamplerDesc nearestMip = SamplerDesc::trilinear();
    nearestMip.mipMode = MipMode::Nearest;
    SamplerDesc biased = SamplerDesc::trilinear();
    biased.lodBias = 1.0f;
    for (const Filtering& filtering :
         {Filtering{"NearestMagnified", SamplerDesc::nearest(), SceneKind::Quad},
          Filtering{"BilinearMagnified", SamplerDesc::bilinear(), SceneKind::Quad},
          Filtering{"Trilinear", SamplerDesc::trilinear(), SceneKind::QuadMinified},
          Filtering{"NearestMip", nearestMip, SceneKind::QuadMinified},
          Filtering{"TrilinearLodBias", biased, SceneKind::QuadMinified},
          Filtering{"TrilinearSphere", SamplerDesc::trilinear(), SceneKind::Sphere}})
        for (BaseFormat format : {BaseFormat::Rgba, BaseFormat::Luminance})
            for (ColorSpace space : {ColorSpace::Linear, ColorSpace::Srgb}) {
                const bool minified = filtering.scene != SceneKind::Quad;
                cases.push_back(
                    {.name = std::string("Filter_") + filtering.name + "_" +
                             identifier(baseFormatInfo(format).name) +
                             (space == ColorSpace::Srgb ? "_srgb" : "_linear"),
                     .make =
                         [=] {
                             Technique t;
                             t.name = "filter";
                             t.material.diffuse = kDiffuse;
                             TextureSource source;
                             // 16-texel squares when minified: still visible at the levels read.
                             source.procedural = {.kind = ProceduralKind::Checker,
                                                  .size = minified ? 64 : 16,
                                                  .cells = 4,
                                                  .colorA = {0.8f, 0.3f, 0.2f, 0.9f},
                                                  .colorB = {0.2f, 0.9f, 0.7f, 0.3f}};
                             source.baseFormat = format;
                             source.colorSpace = space;
                             source.mipmaps = minified;
                             Stage s = textured(source, filtering.sampler);
                             s.mode = EnvMode::Modulate;
                             t.stages = {s};
                             return t;
                         },
                     .scene = filtering.scene,
                     .bounds = {.multitexture = 2, .multipass32 = 2, .multipass16 = 2, .multipass8 = 2}});
            }
    return cases;
}

// ---- Texture matrix -------------------------------------------------------------------------------------
std::vector<OracleCase> textureMatrixCases() {
    std::vector<OracleCase> cases;
    struct Transform {
        const char* name;
        glm::vec2 offset, scale;
        float degrees;
    };
    for (const Transform& m : {Transform{"Offset", {0.3f, -0.2f}, {1.0f, 1.0f}, 0.0f},
                               Transform{"Scale", {0.0f, 0.0f}, {2.5f, 0.75f}, 0.0f},
                               Transform{"Rotate30", {0.1f, 0.1f}, {1.5f, 1.5f}, 30.0f}})
        cases.push_back({.name = std::string("TextureMatrix_") + m.name,
                         .make =
                             [=] {
                                 Technique t;
                                 t.name = "texture-matrix";
                                 t.material.diffuse = kDiffuse;
                                 Stage s = textured(twoColours(BaseFormat::Rgba), SamplerDesc::bilinear());
                                 s.textureMatrix = textureMatrixFrom(m.offset, m.scale, m.degrees);
                                 t.stages = {s};
                                 return t;
                             },
                         .bounds = {.multitexture = 2, .multipass32 = 2, .multipass16 = 2, .multipass8 = 2}});
    return cases;
}

// ---- Texgen per vertex, on a sphere and a torus in perspective ------------------------------------------
// Coordinates are computed per vertex in float by both and interpolated perspective-correctly; the sampled
// texture is smooth and mip-mapped. Per-vertex float differences move coordinates by far less than a texel,
// but where the footprint's LOD straddles a level boundary the two may pick slightly different weights:
// 3/255, and 1 % of the pixels up to 12/255 (texel edges of the checker's bilinear-filtered squares).
std::vector<OracleCase> texgenCases() {
    std::vector<OracleCase> cases;
    struct Texgen {
        const char* name;
        TexCoordSource source;
        bool toUnitSquare; // REFLECTION_MAP, NORMAL_MAP: map [-1, 1] to [0, 1] by the texture matrix
        bool projective;
    };
    const OracleBounds bounds{.multitexture = 3,
                              .multipass32 = 3,
                              .multipass16 = 3,
                              .multipass8 = 3,
                              .fraction = 0.01,
                              .hardFail = 12};
    for (SceneKind scene : {SceneKind::Sphere, SceneKind::Torus})
        for (const Texgen& g : {Texgen{"ObjectLinear", TexCoordSource::ObjectLinear, false, false},
                                Texgen{"ObjectLinearProjective", TexCoordSource::ObjectLinear, false, true},
                                Texgen{"EyeLinear", TexCoordSource::EyeLinear, false, false},
                                Texgen{"SphereMap", TexCoordSource::SphereMap, false, false},
                                Texgen{"ReflectionMap", TexCoordSource::ReflectionMap, true, false},
                                Texgen{"NormalMap", TexCoordSource::NormalMap, true, false}})
            cases.push_back(
                {.name =
                     std::string("Texgen_") + g.name + (scene == SceneKind::Sphere ? "_sphere" : "_torus"),
                 .make =
                     [=] {
                         Technique t;
                         t.name = "texgen";
                         t.material.diffuse = {0.9f, 0.8f, 0.7f, 1.0f};
                         TextureSource source;
                         source.procedural = {.kind = ProceduralKind::Checker,
                                              .size = 64,
                                              .cells = 4,
                                              .colorA = {0.9f, 0.3f, 0.1f, 1.0f},
                                              .colorB = {0.1f, 0.4f, 0.9f, 1.0f}};
                         source.colorSpace = ColorSpace::Linear;
                         Stage s = textured(source, SamplerDesc::trilinear());
                         s.texCoord.source = g.source;
                         s.texCoord.evaluation = Evaluation::PerVertex;
                         s.texCoord.planes = {glm::vec4(0.5f, 0.2f, 0.0f, 0.5f),
                                              glm::vec4(0.0f, 0.3f, 0.6f, 0.5f), glm::vec4(0.0f),
                                              g.projective ? glm::vec4(0.1f, 0.2f, 0.3f, 1.5f)
                                                           : glm::vec4(0.0f)};
                         if (g.source == TexCoordSource::EyeLinear)
                             s.texCoord.eyePlaneModelView = glm::lookAt(
                                 glm::vec3(0.5f, -2.0f, 1.0f), glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, 1.0f));
                         if (g.toUnitSquare)
                             s.textureMatrix = textureMatrixFrom({0.5f, 0.5f}, {0.5f, 0.5f}, 0.0f);
                         t.stages = {s};
                         return t;
                     },
                 .scene = scene,
                 .bounds = bounds});
    return cases;
}

// ---- Per-vertex lighting and the primary colours GL has -------------------------------------------------
// GL lights per vertex with the engine's formula (see gl_render.cpp); both evaluate it in float and
// interpolate it: 2/255 (pow and normalization may round differently in the last bits).
std::vector<OracleCase> lightingCases() {
    std::vector<OracleCase> cases;
    const OracleBounds bounds{.multitexture = 2, .multipass32 = 2, .multipass16 = 2, .multipass8 = 3};
    for (SceneKind scene : {SceneKind::Sphere, SceneKind::Torus})
        for (PrimaryColor primary : {PrimaryColor::LightingPerVertex, PrimaryColor::DiffusePerVertex,
                                     PrimaryColor::SpecularPerVertex})
            cases.push_back({.name = "Lighting_" + identifier(primaryColorName(primary)) +
                                     (scene == SceneKind::Sphere ? "_sphere" : "_torus"),
                             .make =
                                 [=] {
                                     Technique t;
                                     t.name = "lighting";
                                     t.primary = primary;
                                     t.material = {.diffuse = {0.8f, 0.6f, 0.4f, 0.7f},
                                                   .specular = {0.6f, 0.6f, 0.5f},
                                                   .shininess = 24.0f};
                                     Stage s =
                                         textured(twoColours(BaseFormat::Rgb, 8), SamplerDesc::trilinear());
                                     s.texture.mipmaps = true;
                                     s.mode = primary == PrimaryColor::SpecularPerVertex ? EnvMode::Add
                                                                                         : EnvMode::Modulate;
                                     t.stages = {s};
                                     return t;
                                 },
                             .scene = scene,
                             .bounds = bounds});
    cases.push_back({.name = "Primary_VertexColor_sphere",
                     .make =
                         [] {
                             Technique t;
                             t.name = "vertex-colour";
                             t.primary = PrimaryColor::VertexColor;
                             Stage s =
                                 textured(twoColours(BaseFormat::Luminance, 8), SamplerDesc::trilinear());
                             s.texture.mipmaps = true;
                             t.stages = {s};
                             return t;
                         },
                     .scene = SceneKind::Sphere,
                     .bounds = bounds,
                     .prepareMesh =
                         [](MeshData& mesh) {
                             for (Vertex& v : mesh.vertices)
                                 v.color = glm::vec4(0.5f * v.normal + 0.5f, 0.5f + 0.4f * v.normal.z);
                         }});
    return cases;
}

// ---- State a technique sets as GL does ------------------------------------------------------------------
// Face culling with two-sided lighting on an alpha-tested sphere whose holes show its inside; the technique's
// own light (coloured, directional or a point); COLOR_MATERIAL; texgen set per coordinate; FRAMEBUFFER
// passes with their own alpha test and blend factors. Per-vertex lighting as in the group above (2/255; 3
// through RGBA8); nearest texels elsewhere (1/255). Through the holes the far inside is drawn by both.
std::vector<OracleCase> stateCases() {
    std::vector<OracleCase> cases;
    const OracleBounds lit{.multitexture = 2, .multipass32 = 2, .multipass16 = 2, .multipass8 = 3};
    auto holes = [] {
        Stage s = textured(checkerSource(16, 8, {0.95f, 0.6f, 0.2f, 1.0f}, {0.2f, 0.4f, 0.9f, 0.0f}));
        s.textureMatrix = textureMatrixFrom({0.0f, 0.0f}, {2.0f, 1.0f}, 0.0f);
        return s;
    };
    for (CullMode cull : {CullMode::None, CullMode::Front, CullMode::Back})
        for (bool twoSide : {false, true}) {
            if (cull == CullMode::Back && twoSide) continue; // no back face is drawn
            cases.push_back(
                {.name = "State_Cull_" + identifier(cullModeName(cull)) + (twoSide ? "_TwoSide" : "_OneSide"),
                 .make =
                     [=] {
                         Technique t;
                         t.name = "cull";
                         t.cull = cull;
                         t.lightModel.twoSide = twoSide;
                         t.primary = PrimaryColor::LightingPerVertex;
                         t.material = {.diffuse = {0.9f, 0.85f, 0.8f, 1.0f},
                                       .specular = {0.4f, 0.4f, 0.4f},
                                       .shininess = 16.0f};
                         t.alphaTest = {.function = CompareFunction::Greater, .reference = 0.5f};
                         t.stages = {holes()};
                         return t;
                     },
                 .scene = SceneKind::Sphere,
                 .bounds = lit});
        }
    struct LightCase {
        const char* name;
        Light light;
        bool colorMaterial;
    };
    for (const LightCase& given : {LightCase{"Directional_Coloured",
                                             {.position = {-0.4f, -0.6f, 0.7f, 0.0f},
                                             .diffuse = {1.0f, 0.7f, 0.4f},
                                             .specular = {0.3f, 0.6f, 1.0f},
                                             .ambient = {0.05f, 0.1f, 0.2f}},
                                             false},
                                   LightCase{"Point", {.position = {0.3f, -2.0f, 1.5f, 1.0f}}, false},
                                   LightCase{"ColorMaterial", {}, true}})
        cases.push_back({.name = std::string("State_Light_") + given.name,
                         .make =
                             [given] {
                                 Technique t;
                                 t.name = "light";
                                 t.light = given.light;
                                 t.primary = PrimaryColor::LightingPerVertex;
                                 t.material = {.diffuse = {0.8f, 0.75f, 0.7f, 1.0f},
                                               .specular = {0.6f, 0.6f, 0.6f},
                                               .shininess = 20.0f,
                                               .colorMaterial = given.colorMaterial};
                                 t.stages = {textured(twoColours(BaseFormat::Rgb, 8))};
                                 return t;
                             },
                         .scene = SceneKind::Sphere,
                         .bounds = lit,
                         .prepareMesh =
                             [](MeshData& mesh) {
                                 for (Vertex& v : mesh.vertices)
                                     v.color = glm::vec4(0.5f * v.normal + 0.5f, 0.9f);
                             }});
    cases.push_back({.name = "State_TexgenPerCoordinate",
                     .make =
                         [] {
                             Technique t;
                             t.name = "texgen-per-coordinate";
                             Stage s = textured(twoColours(BaseFormat::Rgb, 8), SamplerDesc::nearest());
                             s.mode = EnvMode::Replace;
                             s.texCoord.evaluation = Evaluation::PerVertex;
                             s.texCoord.perCoordinate = {TexGenMode::ObjectLinear, TexGenMode::Off,
                                                         TexGenMode::Off, TexGenMode::EyeLinear};
                             s.texCoord.planes = {glm::vec4(0.35f, 0.2f, 0.0f, 0.5f), glm::vec4(0.0f),
                                                  glm::vec4(0.0f), glm::vec4(0.0f, 0.0f, -0.08f, 0.6f)};
                             t.stages = {s};
                             return t;
                         },
                     .scene = SceneKind::Sphere,
                     .bounds = {.fraction = 0.01, .hardFail = 255.0}}); // texel edges under projective q
    cases.push_back({.name = "State_FourUvSets",
                     .make =
                         [] {
                             Technique t;
                             t.name = "four-uv-sets";
                             for (int set = 0; set < kUvSets; ++set) {
                                 Stage s = textured(twoColours(BaseFormat::Rgb, 2 + 2 * set));
                                 s.texCoord.source = set == 0   ? TexCoordSource::Uv0
                                                     : set == 1 ? TexCoordSource::Uv1
                                                     : set == 2 ? TexCoordSource::Uv2
                                                                : TexCoordSource::Uv3;
                                 s.mode = set == 0 ? EnvMode::Replace : EnvMode::Modulate;
                                 t.stages.push_back(s);
                             }
                             return t;
                         },
                     .bounds = {.multipass8 = 4},
                     .prepareMesh =
                         [](MeshData& mesh) {
                             for (Vertex& v : mesh.vertices) {
                                 v.uv2 = {2.0f * v.uv0.y, 1.5f * v.uv0.x};
                                 v.uv3 = {0.25f + 3.0f * v.uv0.x, 0.5f - v.uv0.y};
                             }
                         }});
    cases.push_back(
        {.name = "State_FramebufferPasses",
         .make =
             [] {
                 Technique t;
                 t.name = "framebuffer-passes";
                 t.material.diffuse = {0.9f, 0.8f, 0.7f, 1.0f};
                 t.stages = {textured(twoColours(BaseFormat::Rgb, 8))};
                 Stage lightMap =
                     textured(checkerSource(8, 2, {1.0f, 0.8f, 0.6f, 1.0f}, {0.4f, 0.6f, 0.8f, 1.0f}));
                 lightMap.mode = EnvMode::Replace;
                 Stage decal = textured(twoColours(BaseFormat::Rgba, 4));
                 decal.mode = EnvMode::Replace;
                 decal.textureMatrix = textureMatrixFrom({0.0f, 0.0f}, {1.0f, 1.0f}, 30.0f);
                 t.passes = {ExtraPass{.name = "light_map",
                                       .stages = {lightMap},
                                       .target = PassTarget::Framebuffer,
                                       .blending = {.enable = true,
                                                    .source = BlendFactor::DstColor,
                                                    .destination = BlendFactor::Zero}},
                             ExtraPass{.name = "decal",
                                       .stages = {decal},
                                       .target = PassTarget::Framebuffer,
                                       .alphaTest = {.function = CompareFunction::Greater, .reference = 0.5f},
                                       .blending = {.enable = true}}};
                 return t;
             },
         .bounds = {.multipass8 = 2}});
    return cases;
}

// ---- Alpha test, blending, depth test -------------------------------------------------------------------
// REPLACE of an RGBA texture with alphas 204/255 and 102/255 against the reference 0.4 (= 102/255 exactly):
// every function has texels on both sides, or equal, and both compare 8-bit values.
std::vector<OracleCase> fragmentCases() {
    std::vector<OracleCase> cases;
    for (CompareFunction f :
         {CompareFunction::Never, CompareFunction::Less, CompareFunction::Equal, CompareFunction::LessOrEqual,
          CompareFunction::Greater, CompareFunction::NotEqual, CompareFunction::GreaterOrEqual,
          CompareFunction::Always})
        cases.push_back({.name = "AlphaTest_" + identifier(compareFunctionName(f)),
                         .make =
                             [=] {
                                 Technique t;
                                 t.name = "alpha-test";
                                 Stage s = textured(twoColours(BaseFormat::Rgba));
                                 s.mode = EnvMode::Replace;
                                 t.stages = {s};
                                 t.alphaTest = {.function = f, .reference = 0.4f};
                                 return t;
                             },
                         .clearColor = {0.1f, 0.2f, 0.3f, 1.0f},
                         // NEVER, and LESS (no texel alpha is below 0.4), leave only the clear colour.
                         .varies = f != CompareFunction::Never && f != CompareFunction::Less});
    struct BlendCase {
        const char* name;
        BlendFactor source, destination;
    };
    for (const BlendCase& b :
         {BlendCase{"SrcAlpha_OneMinusSrcAlpha", BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha},
          BlendCase{"One_One", BlendFactor::One, BlendFactor::One},
          BlendCase{"DstColor_Zero", BlendFactor::DstColor, BlendFactor::Zero},
          BlendCase{"Zero_SrcColor", BlendFactor::Zero, BlendFactor::SrcColor},
          BlendCase{"OneMinusDstAlpha_DstAlpha", BlendFactor::OneMinusDstAlpha, BlendFactor::DstAlpha},
          BlendCase{"Constant_OneMinusConstant", BlendFactor::ConstantColor,
                    BlendFactor::OneMinusConstantColor}})
        cases.push_back({.name = std::string("Blend_") + b.name,
                         .make =
                             [=] {
                                 Technique t;
                                 t.name = "blend";
                                 t.material.diffuse = kDiffuse;
                                 Stage s = textured(twoColours(BaseFormat::Rgba), SamplerDesc::bilinear());
                                 t.stages = {s};
                                 t.blending = {.enable = true,
                                               .source = b.source,
                                               .destination = b.destination,
                                               .constant = {0.3f, 0.6f, 0.8f, 0.5f}};
                                 return t;
                             },
                         .bounds = {.multitexture = 2, .multipass32 = 2, .multipass16 = 2, .multipass8 = 2},
                         .clearColor = {0.2f, 0.4f, 0.6f, 0.5f}});
    // The torus hides parts of itself: the depth function decides which.
    for (CompareFunction f : {CompareFunction::Less, CompareFunction::LessOrEqual, CompareFunction::Always})
        for (bool write : {true, false})
            cases.push_back(
                {.name = "Depth_" + identifier(compareFunctionName(f)) + (write ? "_write" : "_nowrite"),
                 .make =
                     [=] {
                         Technique t;
                         t.name = "depth";
                         t.primary = PrimaryColor::DiffusePerVertex;
                         t.material.diffuse = {0.9f, 0.7f, 0.5f, 1.0f};
                         Stage s = textured(twoColours(BaseFormat::Rgb, 8), SamplerDesc::trilinear());
                         s.texture.mipmaps = true;
                         t.stages = {s};
                         t.depth = {.test = true, .write = write, .function = f};
                         return t;
                     },
                 .scene = SceneKind::Torus,
                 .bounds = {.multitexture = 2, .multipass32 = 2, .multipass16 = 2, .multipass8 = 3}});
    return cases;
}

INSTANTIATE_TEST_SUITE_P(EnvModes, Compare, ::testing::ValuesIn(envModeCases()), caseName);
INSTANTIATE_TEST_SUITE_P(Combine, Compare, ::testing::ValuesIn(combineCases()), caseName);
INSTANTIATE_TEST_SUITE_P(Crossbar, Compare, ::testing::ValuesIn(crossbarCases()), caseName);
INSTANTIATE_TEST_SUITE_P(MultiTexture, Compare, ::testing::ValuesIn(multiTextureCases()), caseName);
INSTANTIATE_TEST_SUITE_P(Wrap, Compare, ::testing::ValuesIn(wrapCases()), caseName);
INSTANTIATE_TEST_SUITE_P(Filter, Compare, ::testing::ValuesIn(filterCases()), caseName);
INSTANTIATE_TEST_SUITE_P(TextureMatrix, Compare, ::testing::ValuesIn(textureMatrixCases()), caseName);
INSTANTIATE_TEST_SUITE_P(Texgen, Compare, ::testing::ValuesIn(texgenCases()), caseName);
INSTANTIATE_TEST_SUITE_P(Lighting, Compare, ::testing::ValuesIn(lightingCases()), caseName);
INSTANTIATE_TEST_SUITE_P(Fragment, Compare, ::testing::ValuesIn(fragmentCases()), caseName);
INSTANTIATE_TEST_SUITE_P(State, Compare, ::testing::ValuesIn(stateCases()), caseName);

// ---- The benchmark against GL ---------------------------------------------------------------------------
// texgraph-bench-gl runs each scene in texgraph's three forms and GL's two, and writes a ledger whose times
// are positive and whose every form draws what GL's multi-texture pass draws (trilinear minification: within
// the filter group's steps, and 4/255 through the RGBA8 targets of a four-stage chain). GL's multi-pass form
// (stages blended by their classic blend functions, written apart from texgraph's lowering) agrees too.
TEST_F(GlOracle, BenchmarkTimesEverySceneInEveryForm) {
    const auto dir = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / "bench-gl";
    std::filesystem::create_directories(dir);
    const auto json = dir / "bench-gl.json";
    const auto result = runProgram("texgraph-bench-gl",
                                   {"--size", "64x64", "--frames", "2", "--rounds", "1", "--json", json.string()});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    std::ifstream in(json);
    const auto ledger = nlohmann::json::parse(in);
    ASSERT_EQ(ledger["results"].size(), 4u * 5u) << ledger.dump(2);
    const auto passesOf = [&](const nlohmann::json& technique, const char* form) {
        for (const auto& entry : ledger["results"])
            if (entry["technique"] == technique && entry["form"] == form) return entry["passes"].get<int>();
        return -1;
    };
    std::map<std::string, int> forms;
    for (const auto& entry : ledger["results"]) {
        ++forms[entry["form"].get<std::string>()];
        EXPECT_GT(entry["wall_median_ms"].get<double>(), 0.0) << entry.dump();
        EXPECT_GT(entry["median_ms"].get<double>(), 0.0) << entry.dump();
        EXPECT_LE(entry["max_error_255"].get<double>(), 4.0) << entry.dump();
        if (entry["form"] == "multipass_in_output")
            EXPECT_EQ(entry["passes"].get<int>() + 1, passesOf(entry["technique"], "multipass"))
                << "combining in the output saves the present pass: " << entry.dump();
    }
    EXPECT_EQ(forms.size(), 5u);
    EXPECT_NE(result.output.find("wall-time ratios texgraph / GL"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("per texture stage"), std::string::npos) << result.output;
}

// ---- What the oracle refuses ----------------------------------------------------------------------------
struct Refusal {
    std::string name;
    std::function<void(Technique&)> change;
    std::string reason; // a part of the message
};

void PrintTo(const Refusal& r, std::ostream* out) {
    *out << r.name;
}

class Refuses : public GlOracle, public ::testing::WithParamInterface<Refusal> {};

TEST_P(Refuses, WithAClearError) {
    const Refusal& r = GetParam();
    Technique technique;
    technique.name = r.name;
    technique.stages = {textured(twoColours(BaseFormat::Rgba))};
    r.change(technique);
    const MeshData plane = makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f});
    try {
        renderWithGl(technique, {.mesh = &plane, .camera = Camera::orthographicOverSquare()});
        FAIL() << r.name << ": the oracle drew a technique it cannot express";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find(r.reason), std::string::npos) << error.what();
    }
}

std::vector<Refusal> refusals() {
    return {
        {"PerPixelLighting", [](Technique& t) { t.primary = PrimaryColor::LightingPerPixel; },
         "per-pixel lighting"},
        {"SurfaceNormal", [](Technique& t) { t.primary = PrimaryColor::SurfaceNormal; }, "SURFACE_NORMAL"},
        {"PerPixelTexgen",
         [](Technique& t) {
             t.stages[0].texCoord.source = TexCoordSource::SphereMap;
             t.stages[0].texCoord.evaluation = Evaluation::PerPixel;
         },
         "per-pixel texgen"},
        {"EnvSource", [](Technique& t) { t.stages[0].texCoord.source = TexCoordSource::EnvironmentLatLong; },
         "ENV_*"},
        {"Bump", [](Technique& t) { t.bump.variant = BumpVariant::ForwardDifference; }, "bump"},
        {"Displacement", [](Technique& t) { t.displacement.tessellationLevel = 4; }, "displacement"},
        {"CubePass",
         [](Technique& t) { t.passes.push_back({.name = "cube", .target = PassTarget::CubeMap}); },
         "extra passes read by a stage"},
        {"PassTexture",
         [](Technique& t) {
             t.stages[0].texture.kind = TextureSource::Kind::Pass;
             t.stages[0].texture.pass = "other";
         },
         "extra pass"},
        {"DecalOnLuminance",
         [](Technique& t) {
             t.stages[0].texture.baseFormat = BaseFormat::Luminance;
             t.stages[0].mode = EnvMode::Decal;
         },
         "DECAL undefined"},
        {"DecalOnAlpha",
         [](Technique& t) {
             t.stages[0].texture.baseFormat = BaseFormat::Alpha;
             t.stages[0].mode = EnvMode::Decal;
         },
         "DECAL undefined"},
    };
}

std::string refusalName(const ::testing::TestParamInfo<Refusal>& info) {
    return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Oracle, Refuses, ::testing::ValuesIn(refusals()), refusalName);

} // namespace
} // namespace texgraph::testing
