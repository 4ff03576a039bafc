// A technique, as plain data: a chain of texture stages (the texture units of fixed-function hardware) with
// their texture, sampler, coordinate source, texture matrix and combine function, plus the primary colour,
// alpha test, blending, depth test and the extra passes whose results stages sample. No Vulkan types: a
// technique is read from JSON, tested on the CPU, and lowered by compile() into passes.
// The semantics are OpenGL 1.4's (glTexEnv, ARB_texture_env_combine/dot3, glTexGen, glAlphaFunc).
#pragma once

#include "texgraph/base_format.hpp"
#include "texgraph/environment_sources.hpp"
#include "texgraph/image.hpp"
#include "texgraph/mipmap.hpp"
#include "texgraph/sampler_desc.hpp"

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace texgraph {

// ---- Texture coordinates --------------------------------------------------------------------------------
// UV0 .. NORMAL_MAP are GL's (the reflection and normal in eye space). The ENV_ sources index an environment
// map in world space, with R = 2 (N . V) N - V (V towards the eye) and environment_map.hpp's formulas:
// ENV_CUBE gives (R, 1) for a cube map; ENV_SPHERE, ENV_LAT_LONG give (s, t, 0, 1); ENV_PARABOLOID_FRONT and
// _BACK give one paraboloid's (s, t, 0, 1) whatever the side of R (outside its disc where R faces the other
// map).
enum class TexCoordSource {
    Uv0,
    Uv1,
    ObjectLinear,
    EyeLinear,
    SphereMap,
    ReflectionMap,
    NormalMap,
    EnvironmentCube,
    EnvironmentSphere,
    EnvironmentLatLong,
    EnvironmentParaboloidFront,
    EnvironmentParaboloidBack,
};
enum class Evaluation {
    PerVertex,
    PerPixel
}; // where texgen runs: interpolated from vertices, or per fragment

struct TexCoordDesc {
    TexCoordSource source = TexCoordSource::Uv0;
    Evaluation evaluation = Evaluation::PerPixel;
    // OBJECT_LINEAR / EYE_LINEAR planes for s, t, r, q (GL defaults: s = x, t = y, r = q = 0). A zero q plane
    // means q is not generated: q = 1.
    std::array<glm::vec4, 4> planes{glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0), glm::vec4(0)};
    // EYE_LINEAR: the modelview matrix in effect when the planes were given; they are used as p * inverse(M).
    glm::mat4 eyePlaneModelView{1.0f};
    bool operator==(const TexCoordDesc&) const = default;
};

// ---- Where a stage's texture comes from ------------------------------------------------------------------
enum class ProceduralKind { Checker, Bricks, Noise, Foliage, SineBumps };

struct ProceduralTexture {
    ProceduralKind kind = ProceduralKind::Checker;
    int size = 256;
    int cells = 8; // checker cells a side, brick rows, octaves, leaf clusters, sine periods
    glm::vec4 colorA{1.0f}, colorB{0, 0, 0, 1}; // checker squares, brick and mortar, or leaves and trunk
    std::uint32_t seed = 1;                     // noise, foliage
    bool operator==(const ProceduralTexture&) const = default;
};

// An environment map as a texture: the representation `map` at `size` texels per side (lat/long 2 size wide)
// made from `from` (the source's `path` for files); a paraboloid stage reads one `layer` (0 front, 1 back).
// Linear float texels; a CUBE map is sampled as a cube (ENV_CUBE), the others as 2D images.
struct EnvironmentSource {
    EnvironmentMapKind map = EnvironmentMapKind::Cube;
    int layer = 0;
    EnvironmentOrigin from = EnvironmentOrigin::Procedural;
    int size = 128;
    bool operator==(const EnvironmentSource&) const = default;
};

struct TextureSource {
    enum class Kind { File, Procedural, Pass, Environment };
    Kind kind = Kind::Procedural;
    std::string path;              // File: an image OpenImageIO reads (relative to the JSON file's folder)
    ProceduralTexture procedural;  // Procedural
    std::string pass;              // Pass: the extra pass whose result is read at this fragment
    EnvironmentSource environment; // Environment (its files: `path`)
    BaseFormat baseFormat = BaseFormat::Rgba;
    ColorSpace colorSpace = ColorSpace::Srgb;
    bool mipmaps = true;
    MipOptions mipOptions; // how the mip levels' alpha is made (plain, or keeping alpha-test coverage)
    bool operator==(const TextureSource&) const = default;
};

// ---- Combine functions -----------------------------------------------------------------------------------
enum class EnvMode { Replace, Modulate, Decal, Blend, Add, Combine };
enum class CombineFunction { Replace, Modulate, Add, AddSigned, Interpolate, Subtract, Dot3Rgb, Dot3Rgba };
enum class SourceKind { Texture, TextureUnit, Constant, PrimaryColor, Previous };
enum class Operand { SrcColor, OneMinusSrcColor, SrcAlpha, OneMinusSrcAlpha };

struct CombineSource {
    SourceKind kind = SourceKind::Texture;
    int unit = 0; // TextureUnit: TEXTUREn
    bool operator==(const CombineSource&) const = default;
};

// One of COMBINE_RGB / COMBINE_ALPHA with its three arguments (ARB_texture_env_combine defaults).
struct CombineChannel {
    CombineFunction function = CombineFunction::Modulate;
    std::array<CombineSource, 3> sources{CombineSource{SourceKind::Texture},
                                         CombineSource{SourceKind::Previous},
                                         CombineSource{SourceKind::Constant}};
    std::array<Operand, 3> operands{Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha};
    int scale = 1; // 1, 2 or 4
    bool operator==(const CombineChannel&) const = default;
};

struct Combine {
    CombineChannel rgb;
    CombineChannel alpha{.operands = {Operand::SrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha}};
    bool operator==(const Combine&) const = default;
};

struct Stage {
    TextureSource texture;
    SamplerDesc sampler;
    TexCoordDesc texCoord;
    glm::mat4 textureMatrix{1.0f};
    EnvMode mode = EnvMode::Modulate;
    Combine combine;          // used when mode is Combine
    glm::vec4 constant{0.0f}; // TEXTURE_ENV_COLOR
    bool operator==(const Stage&) const = default;
};

// The texture matrix as GL users built it: translate(offset) * rotate(degrees about the centre) * scale.
glm::mat4 textureMatrixFrom(glm::vec2 offset, glm::vec2 scale, float rotationDegrees);

// ---- Fragment state --------------------------------------------------------------------------------------
// The colour a chain starts from. Lighting is the material under the frame's light (Blinn-Phong), in full or
// one of its two terms: the diffuse term (ambient + Lambert, with the material's alpha) or the specular term
// alone (with alpha 1, so that GL's ADD env mode, whose alpha is a product, adds colour only, as GL's
// separate specular colour does). The
// specular term on its own lets a gloss map scale it before it is added (the lecture's gloss mapping).
enum class PrimaryColor {
    VertexColor,
    Material,
    LightingPerVertex,
    LightingPerPixel,
    DiffusePerVertex,
    DiffusePerPixel,
    SpecularPerVertex,
    SpecularPerPixel,
    // The shading normal, bumped where the technique bumps, as the colour 0.5 n + 0.5 (alpha 1): for looking
    // at normals and for measuring them.
    SurfaceNormal,
    // The world-space position of the surface as (x, y, z, 1): for measuring geometry (the displaced
    // surface) in a float target. Clamped to [0, 1] like every colour: place the model inside the unit cube.
    SurfacePosition,
};

// What a primary colour is made of, in one table: whether it is lit, where lighting is evaluated, and the
// weights of the diffuse and specular terms.
struct PrimaryColorInfo {
    bool lit = false;
    bool perVertex = false;
    double diffuseWeight = 0.0;
    double specularWeight = 0.0;
};
PrimaryColorInfo primaryColorInfo(PrimaryColor primary);

struct Material {
    glm::vec4 diffuse{1.0f}; // also the colour of PrimaryColor::Material
    glm::vec3 specular{0.0f};
    float shininess = 32.0f;
    bool operator==(const Material&) const = default;
};

enum class CompareFunction { Never, Less, Equal, LessOrEqual, Greater, NotEqual, GreaterOrEqual, Always };

struct AlphaTest {
    CompareFunction function = CompareFunction::Always;
    float reference = 0.0f;
    // GL_SAMPLE_ALPHA_TO_COVERAGE: the pass that writes the output covers a share of each pixel's samples
    // that grows with alpha (with a 4x MSAA output: 0 to 4 of 4), instead of all or nothing. It needs a
    // multisampled output to mean anything; it is independent of `function`, which still discards first.
    bool alphaToCoverage = false;
    // With alphaToCoverage and a GREATER or GEQUAL test: an antialiased alpha test. Instead of discarding,
    // the output pass remaps alpha to (alpha - reference) / fwidth(alpha) + 1/2, clamped, so that the share
    // of a pixel's samples covered is the share of its footprint where alpha passes the reference, and not
    // alpha itself (which spreads a soft alpha ramp over many partly covered pixels). On a single-sample
    // output it is the alpha test.
    bool sharpenCoverage = false;
    bool operator==(const AlphaTest&) const = default;
};

enum class BlendFactor {
    Zero,
    One,
    SrcColor,
    OneMinusSrcColor,
    DstColor,
    OneMinusDstColor,
    SrcAlpha,
    OneMinusSrcAlpha,
    DstAlpha,
    OneMinusDstAlpha,
    ConstantColor,
    OneMinusConstantColor
};

// How the technique's final colour meets what is already in the target (not how its passes combine).
struct Blending {
    bool enable = false;
    BlendFactor source = BlendFactor::SrcAlpha;
    BlendFactor destination = BlendFactor::OneMinusSrcAlpha;
    glm::vec4 constant{0.0f}; // glBlendColor: what CONSTANT_COLOR factors read
    bool operator==(const Blending&) const = default;
};

struct DepthTest {
    bool test = true;
    bool write = true;
    CompareFunction function = CompareFunction::Less;
    bool operator==(const DepthTest&) const = default;
};

// ---- Extra passes ----------------------------------------------------------------------------------------
// Where an extra pass renders, and so how a stage that reads it samples it.
enum class PassTarget {
    // Its own stage chain over the same geometry, into an intermediate target; a stage whose texture is
    // {kind: Pass} reads it at the same fragment. (This is how A*B + C*D gets its C*D.)
    SameFragment,
    // Its stage chain on the inside of a box around `cube.center`, rendered from the centre into the six
    // faces of a cube map with 90-degree frusta (the lecture's "render the world six times"); a stage reading
    // it samples the cube map by the direction (s, t, r) of its coordinate after the texture matrix (q is
    // ignored: it only scales the direction), as GL does with REFLECTION_MAP or NORMAL_MAP texgen.
    CubeMap,
};

// The box a cube-map pass draws: its faces are at unit distance from the centre, so face f's texture
// coordinate uv0 (and uv1) is that face's (s, t) in Vulkan's cube-face layout (cube_faces.hpp), the object
// position is the direction from the centre (each coordinate in [-1, 1]) and the normal points inward.
inline constexpr std::uint32_t kMaxCubeCaptureSize =
    4096; // the JSON reader's bound; the device may allow less

struct CubeCapture {
    std::uint32_t size = 64; // pixels per face side
    glm::vec3 center{0.0f};  // world space: where the eye sits for the six faces (lighting, eye-space texgen)
    bool operator==(const CubeCapture&) const = default;
};

struct ExtraPass {
    std::string name;
    std::vector<Stage> stages;
    PrimaryColor primary = PrimaryColor::Material;
    PassTarget target = PassTarget::SameFragment;
    CubeCapture cube; // CubeMap passes
    bool operator==(const ExtraPass&) const = default;
};

// ---- Bump mapping (the lecture's "Bump Mapping", after Blinn) ---------------------------------------------
// A height B(u, v) = scale x height over the surface O(u, v): with Ou, Ov its derivatives (per vertex,
// Vertex::dPdu and dPdv) and n the unit normal, the shading normal is N' = normalize(n + (Bu (n x Ov) - Bv (n
// x Ou)) / |Ou x Ov|), the derivative of O + B n to first order in B. The variants differ in where Bu and Bv
// come from.
enum class BumpVariant {
    None,
    Precomputed,       // a two-channel map of (Bu, Bv), made on the CPU (exactly, for SINE_BUMPS)
    ForwardDifference, // (B(u + du) - B(u)) / du from the height map, du one texel
    CentralDifference, // (B(u + du) - B(u - du)) / 2du
    NormalMap,         // a tangent-space normal map derived from B for a surface with normalMapUvLength
    // A tangent-space normal map supplied as an image (normalMap), in glTF's convention: RGB = 0.5 n + 0.5,
    // +x along u, +y up the image (towards smaller v), +z out of the surface. Converted once on the CPU to
    // the NormalMap variant's (x along Ou, y along Ov) and drawn by the same shader code.
    SuppliedNormalMap,
};
// The precision of what the variant samples: (Bu, Bv) or the normal's (x, y) as RG8 SNORM (scaled to the
// map's largest value), RG16F or RG32F; the finite-difference variants' height as R8 UNORM, R16F or R32F.
enum class BumpStorage { Rg8, Rg16F, Rg32F };

struct BumpMapping {
    BumpVariant variant = BumpVariant::None;
    TextureSource height; // the height in its first channel, read linearly on UV0
    SamplerDesc sampler = SamplerDesc::bilinear();
    float scale = 1.0f; // world units of B per unit of height
    BumpStorage storage = BumpStorage::Rg16F;
    // NormalMap: the world length of one unit of u and of v that the map's slopes are made for. A surface
    // stretched otherwise (a sphere towards its poles) gets tilted normals: the variant's known limit.
    float normalMapUvLength = 1.0f;
    TextureSource normalMap; // SuppliedNormalMap: the image (linear), a file or procedural
    bool operator==(const BumpMapping&) const = default;
};

// ---- Displacement mapping by tessellation (the lecture's "Displacement Mapping")
// ---------------------------- With a level, every pass that draws the technique's meshes sends their
// triangles through the tessellator: each becomes level x level triangles (the same level on every edge, so
// neighbours meet without cracks), every new vertex moves along its normal by scale x height(uv0), and its
// normal is recomputed from the height's slopes and the mesh's dPdu, dPdv. Draws are split so that none makes
// more tessellated vertices than a device keeps (lavapipe drops patches past about 65,536). The CPU form is
// displaceMesh.
struct DisplacementMapping {
    int tessellationLevel = 0; // 0: no displacement; 1 to 64
    TextureSource height;      // the height in its first channel, read as stored values on UV0, level 0
    SamplerDesc sampler = SamplerDesc::bilinear();
    float scale = 1.0f; // world units per unit of height
    bool operator==(const DisplacementMapping&) const = default;
};

struct Technique {
    std::string name;
    std::vector<Stage> stages;
    PrimaryColor primary = PrimaryColor::Material;
    Material material;
    AlphaTest alphaTest;
    Blending blending;
    DepthTest depth;
    std::vector<ExtraPass> passes;
    BumpMapping bump; // the shading normal of every per-pixel lit (and SURFACE_NORMAL) primary colour
    DisplacementMapping displacement;
    bool operator==(const Technique&) const = default;
};

} // namespace texgraph
