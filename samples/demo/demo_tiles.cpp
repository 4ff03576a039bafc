#include "demo_tiles.hpp"

#include "../bump/bump_material.hpp"
#include "../gloss/gloss_material.hpp"
#include "../quake3/quake3_material.hpp"
#include "alpha_forest.hpp"
#include "texgraph/environment_technique.hpp"

namespace texgraph::demo {
namespace {

TextureSource procedural(ProceduralKind kind, int cells, glm::vec4 a, glm::vec4 b,
                         BaseFormat format = BaseFormat::Rgba) {
    TextureSource source;
    source.procedural = {.kind = kind, .size = 128, .cells = cells, .colorA = a, .colorB = b, .seed = 5};
    source.baseFormat = format;
    return source;
}

Stage stage(TextureSource texture, EnvMode mode) {
    Stage s;
    s.texture = std::move(texture);
    s.mode = mode;
    return s;
}

Technique named(std::string name, std::vector<Stage> stages) {
    Technique technique;
    technique.name = std::move(name);
    technique.stages = std::move(stages);
    return technique;
}

} // namespace

std::vector<program::Tile> techniqueTiles() {
    const glm::vec4 cream{0.95f, 0.9f, 0.8f, 1.0f}, blue{0.15f, 0.25f, 0.6f, 0.3f};
    std::vector<program::Tile> tiles;
    // texgraph-texenv: BLEND of a luminance-alpha texture towards the constant colour.
    Stage blend =
        stage(procedural(ProceduralKind::Noise, 4, {}, {}, BaseFormat::LuminanceAlpha), EnvMode::Blend);
    blend.constant = {0.1f, 0.7f, 0.4f, 1.0f};
    tiles.push_back(
        {"texenv: BLEND on LUMINANCE_ALPHA",
         named("texenv",
               {stage(procedural(ProceduralKind::Checker, 4, cream, blue), EnvMode::Replace), blend})});
    // texgraph-combine: DOT3_RGB of the bricks as normals against a constant light direction.
    Stage dot3 =
        stage(procedural(ProceduralKind::Bricks, 6, {0.5f, 0.5f, 1.0f, 1.0f}, {0.8f, 0.5f, 0.7f, 1.0f}),
              EnvMode::Combine);
    dot3.texture.colorSpace = ColorSpace::Linear;
    dot3.constant = {0.7f, 0.6f, 0.9f, 1.0f};
    dot3.combine.rgb = {.function = CombineFunction::Dot3Rgb,
                        .sources = {CombineSource{SourceKind::Texture}, CombineSource{SourceKind::Constant},
                                    CombineSource{SourceKind::Constant}}};
    tiles.push_back({"combine: DOT3_RGB", named("combine", {dot3})});
    // texgraph-wrap: MIRRORED_REPEAT over [-1, 2].
    Stage mirrored =
        stage(procedural(ProceduralKind::Checker, 3, cream, {0.7f, 0.2f, 0.1f, 1.0f}), EnvMode::Replace);
    mirrored.sampler = SamplerDesc::nearest(Wrap::MirroredRepeat);
    mirrored.textureMatrix = textureMatrixFrom({0.1f, 0.0f}, {1.0f, 1.0f}, 15.0f);
    tiles.push_back({"wrap: MIRRORED_REPEAT", named("wrap", {mirrored}), {-1.0f, -1.0f}, {2.0f, 2.0f}});
    // texgraph-texgen: a per-pixel sphere map on a torus.
    Stage sphere =
        stage(procedural(ProceduralKind::Checker, 7, cream, {0.1f, 0.3f, 0.7f, 1.0f}), EnvMode::Modulate);
    sphere.texCoord.source = TexCoordSource::SphereMap;
    Technique texgen = named("texgen", {sphere});
    texgen.primary = PrimaryColor::LightingPerPixel;
    tiles.push_back({"texgen: SPHERE_MAP on a torus", texgen, {}, {}, makeTorus(1.0f, 0.4f, 48, 24)});
    // texgraph-multitexture: colour times a light map on UV1.
    Stage lightMap =
        stage(procedural(ProceduralKind::Noise, 3, {}, {}, BaseFormat::Luminance), EnvMode::Modulate);
    lightMap.texCoord.source = TexCoordSource::Uv1;
    tiles.push_back(
        {"multitexture: colour x light map",
         named("lightmap",
               {stage(procedural(ProceduralKind::Bricks, 8, {0.7f, 0.3f, 0.2f, 1}, cream), EnvMode::Replace),
                lightMap})});
    // texgraph-abcd: A*B + C*D with C*D in an extra pass.
    Technique abcd =
        named("abcd",
              {stage(procedural(ProceduralKind::Checker, 4, {0.8f, 0.2f, 0.2f, 1}, {0.2f, 0.2f, 0.8f, 1}),
                     EnvMode::Replace),
               stage(procedural(ProceduralKind::Noise, 4, {}, {}, BaseFormat::Luminance), EnvMode::Modulate),
               stage(TextureSource{.kind = TextureSource::Kind::Pass, .pass = "cd"}, EnvMode::Add)});
    abcd.passes.push_back(
        {.name = "cd",
         .stages = {
             stage(procedural(ProceduralKind::Bricks, 8, {0.3f, 0.3f, 0.0f, 1}, {0, 0, 0, 1}),
                   EnvMode::Replace),
             stage(procedural(ProceduralKind::Noise, 2, {}, {}, BaseFormat::Luminance), EnvMode::Modulate)}});
    tiles.push_back({"abcd: A*B + C*D", abcd});
    // texgraph-multitexture with a cube-map pass: the sky box rendered into a cube map, reflected by a
    // sphere.
    Stage sky =
        stage(procedural(ProceduralKind::Checker, 4, cream, {0.3f, 0.35f, 0.4f, 1}), EnvMode::Replace);
    Stage tint =
        stage(procedural(ProceduralKind::Checker, 2, {1.0f, 0.45f, 0.25f, 1}, {0.25f, 0.5f, 1.0f, 1}),
              EnvMode::Modulate);
    tint.texture.procedural.size = 2;
    tint.sampler = SamplerDesc::nearest(Wrap::ClampToEdge);
    tint.texCoord = {
        .source = TexCoordSource::ObjectLinear,
        .planes = {glm::vec4(0.5f, 0, 0, 0.5f), glm::vec4(0, 0, 0.5f, 0.5f), glm::vec4(0), glm::vec4(0)}};
    Stage mirror = stage(TextureSource{.kind = TextureSource::Kind::Pass, .pass = "sky"}, EnvMode::Replace);
    mirror.texCoord.source = TexCoordSource::ReflectionMap;
    Technique reflection = named("cube_reflection", {mirror});
    reflection.passes.push_back(
        {.name = "sky", .stages = {sky, tint}, .target = PassTarget::CubeMap, .cube = {.size = 128}});
    tiles.push_back({"cube-map pass: the sky reflected", reflection, {}, {}, makeUvSphere(1.2f, 64, 32)});
    // texgraph-gloss: the worn tile floor, its highlight broken up by the gloss map.
    tiles.push_back({"gloss: worn tiles",
                     samples::glossTechnique(samples::wornTiles(), true),
                     {},
                     {},
                     samples::tiltedSquare(samples::glintNormal())});
    // texgraph-quake3: the many-stage material.
    tiles.push_back({"quake3: base, light map, specular, glow, fog, flash", samples::quake3Material()});
    // texgraph-alphatest: a tree on a quad, cut out by the alpha test, its mips keeping the tree's coverage.
    tiles.push_back({"alphatest: a tree cut out by GREATER 0.5",
                     program::treeTechnique(program::AlphaUse::Test, MipAlpha::PreserveCoverage)});
    // texgraph-bump: bricks on a torus, bumped by a precomputed slope map.
    tiles.push_back({"bump: precomputed slopes on a torus",
                     samples::bumpedBricks(BumpVariant::Precomputed, BumpStorage::Rg16F, 0.03f),
                     {},
                     {},
                     makeTorus(1.2f, 0.5f, 96, 48)});
    // texgraph-displacement: the same bricks and height, the torus cut and displaced by the tessellation
    // shaders (level 4).
    Technique displacedBricks = samples::bumpedBricks(BumpVariant::None, BumpStorage::Rg16F, 0.08f, 8);
    displacedBricks.displacement = {.tessellationLevel = 4,
                                    .height = displacedBricks.bump.height,
                                    .sampler = displacedBricks.bump.sampler,
                                    .scale = 0.08f};
    tiles.push_back({"displacement: the torus tessellated and displaced",
                     displacedBricks,
                     {},
                     {},
                     makeTorus(1.2f, 0.5f, 48, 24)});
    // texgraph-envmap: the closed-form sky reflected by a mirror torus through each representation.
    for (const EnvironmentMapKind kind : kEnvironmentMapKinds)
        tiles.push_back({"envmap: " + std::string(environmentMapKindName(kind)) + " mirror",
                         reflectiveTechnique("envmap", {.map = kind, .size = 64}),
                         {},
                         {},
                         makeTorus(1.2f, 0.5f, 64, 32)});
    return tiles;
}

} // namespace texgraph::demo
