#include "reference/reference_fragment.hpp"

#include "reference/reference_cube_sampling.hpp"
#include "reference/reference_sampling.hpp"
#include "texgraph/cube_faces.hpp"
#include "texgraph/environment_map.hpp"
#include "texgraph/error.hpp"
#include "texgraph/image_lighting.hpp"
#include "texgraph/texture_source_images.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace texgraph {
namespace {

// Varyings are interpolated component by component with the perspective-correct weights.
template <typename T>
T interpolate(const std::array<T, 3>& values, const glm::dvec3& weights) {
    return values[0] * weights[0] + values[1] * weights[1] + values[2] * weights[2];
}

ShadedVertex interpolate(const FragmentSite& site, const glm::dvec3& weights) {
    const auto& v = site.vertices;
    auto of = [&](auto member) {
        return interpolate(std::array{(*v[0]).*member, (*v[1]).*member, (*v[2]).*member}, weights);
    };
    auto ofSurface = [&](auto member) {
        return interpolate(std::array{v[0]->surface.*member, v[1]->surface.*member, v[2]->surface.*member},
                           weights);
    };
    ShadedVertex result;
    result.surface.objectPosition = ofSurface(&ReferenceVertex::objectPosition);
    result.surface.eyePosition = ofSurface(&ReferenceVertex::eyePosition);
    result.surface.eyeNormal = ofSurface(&ReferenceVertex::eyeNormal);
    result.surface.uv0 = ofSurface(&ReferenceVertex::uv0);
    result.surface.uv1 = ofSurface(&ReferenceVertex::uv1);
    result.surface.uv2 = ofSurface(&ReferenceVertex::uv2);
    result.surface.uv3 = ofSurface(&ReferenceVertex::uv3);
    result.surface.eyeToWorld = v[0]->surface.eyeToWorld; // one view for the whole triangle
    result.worldPosition = of(&ShadedVertex::worldPosition);
    result.worldNormal = of(&ShadedVertex::worldNormal);
    result.color = of(&ShadedVertex::color);
    return result;
}

// texgen.glsl normalizes the eye normal it is given (texgenNormal); referenceTexCoord expects it unit
// length. A normal without a usable length faces the viewer, by the same rule and limits as the shader's.
glm::dvec4 texCoordAt(const TexCoordDesc& texCoord, ReferenceVertex surface) {
    const double lengthSquared = glm::dot(surface.eyeNormal, surface.eyeNormal);
    surface.eyeNormal = lengthSquared > 1e-30 && lengthSquared < 1e30
                            ? surface.eyeNormal / std::sqrt(lengthSquared)
                            : -glm::normalize(glm::dvec3(surface.eyePosition) / surface.eyePosition.w);
    return referenceTexCoord(texCoord, surface);
}

// A value as a target of `precision` stores it: RGBA8 UNORM rounds to the nearest of 255 steps (after
// clamping); RGBA16F keeps 11 significant bits, rounding toward zero as lavapipe does (measured: its
// renders match this exactly; Vulkan leaves the rounding of float conversions to the implementation, so a
// device that rounds to nearest differs by at most half a step, 2^-12 relative); RGBA32F keeps the float.
double stored(double value, IntermediatePrecision precision) {
    switch (precision) {
    case IntermediatePrecision::Rgba8:
        return std::nearbyint(std::clamp(value, 0.0, 1.0) * 255.0) / 255.0;
    case IntermediatePrecision::Rgba16F: {
        if (value == 0.0) return 0.0;
        const int exponent = std::max(std::ilogb(value), -14); // below 2^-14 the spacing is fixed: subnormals
        const double spacing = std::ldexp(1.0, exponent - 10);
        return std::trunc(value / spacing) * spacing;
    }
    case IntermediatePrecision::Rgba32F:
        return static_cast<float>(value);
    }
    return value;
}

// The frame's image lighting at one fragment, looked up as the device does: irradiance from the
// coefficients (never below zero), the prefiltered cube trilinearly at level roughness x (levels - 1) in the
// reflected direction, the albedo table bilinearly at (n.v, roughness) with edges clamped.
class FragmentImageLighting final : public ImageLightingLookup {
public:
    FragmentImageLighting(const ReferenceImageLighting& lighting,
                          const std::vector<std::array<Image, 6>>& levels, const glm::dvec3& worldNormal,
                          const glm::dvec3& worldToEye, const glm::dvec3& worldPosition, bool punctualLights)
        : lighting_(lighting), levels_(levels), worldPosition_(worldPosition),
          punctualLights_(punctualLights) {
        const auto unit = [](const glm::dvec3& v) {
            const double lengthSquared = glm::dot(v, v);
            return lengthSquared > 1e-30 && lengthSquared < 1e30 ? v / std::sqrt(lengthSquared)
                                                                 : glm::dvec3(0.0, 0.0, 1.0);
        };
        normal_ = unit(lighting.environmentFromWorld * worldNormal);
        toEye_ = unit(lighting.environmentFromWorld * worldToEye);
        worldNormal_ = unit(worldNormal);
        worldToEye_ = unit(worldToEye);
        reflected_ = 2.0 * glm::dot(normal_, toEye_) * normal_ - toEye_;
    }
    glm::dvec3 irradiance() const override {
        return lighting_.environmentIntensity *
               glm::max(evaluateIrradiance(lighting_.environment->irradiance, normal_), glm::dvec3(0.0));
    }
    glm::dvec3 prefiltered(double roughness) const override { return cubeAt(reflected_, roughness); }
    glm::dvec3 transmitted(double roughness) const override { return cubeAt(-toEye_, roughness); }
    double nDotV() const override { return imageLightingNDotV(normal_, toEye_); }
    glm::dvec2 albedo(double roughness) const override {
        const std::span<const Image> table(lighting_.albedoTable, 1);
        const auto v = sampleReferenceMip(table, SamplerDesc::bilinear(Wrap::ClampToEdge),
                                          imageLightingNDotV(normal_, toEye_), roughness, 0.0);
        return {v[0], v[1]};
    }
    double exposure() const override { return lighting_.exposure; }
    glm::dvec3 punctual(const glm::dvec3& baseColor, double metallic, double roughness,
                        const glm::dvec3& dielectricF0, double specularWeight,
                        double diffuseWeight) const override {
        if (!punctualLights_) return glm::dvec3(0.0);
        return punctualLightRadiance(baseColor, metallic, roughness, worldNormal_, worldToEye_,
                                     worldPosition_, lighting_.punctual, dielectricF0, specularWeight,
                                     diffuseWeight);
    }
    glm::dvec3 punctualSheen(const glm::dvec3& color, double roughness) const override {
        if (!punctualLights_) return glm::dvec3(0.0);
        return punctualSheenRadiance(color, roughness, worldNormal_, worldToEye_, worldPosition_,
                                     lighting_.punctual);
    }

private:
    // The prefiltered cube trilinearly, in a map-frame direction, at level roughness x (levels - 1).
    glm::dvec3 cubeAt(const glm::dvec3& direction, double roughness) const {
        const double level = roughness * static_cast<double>(levels_.size() - 1);
        const auto below = static_cast<std::size_t>(std::floor(level));
        const std::size_t above = std::min(below + 1, levels_.size() - 1);
        const double t = level - static_cast<double>(below);
        const auto at = [&](std::size_t l) {
            const auto v = sampleReferenceCube(levels_[l], Filter::Linear, direction);
            return glm::dvec3(v[0], v[1], v[2]);
        };
        return lighting_.environmentIntensity * glm::mix(at(below), at(above), t);
    }

    const ReferenceImageLighting& lighting_;
    const std::vector<std::array<Image, 6>>& levels_;
    glm::dvec3 normal_, toEye_, reflected_, worldNormal_, worldToEye_, worldPosition_;
    bool punctualLights_;
};

// Two-sided lighting lights a back-facing fragment with its normals turned around (-1); otherwise +1.
double normalSide(const Technique& technique, const FragmentSite& site) {
    return technique.lightModel.twoSide && !site.frontFacing ? -1.0 : 1.0;
}

} // namespace

ShadedVertex shadeVertex(const Vertex& vertex, const glm::dmat4& model, const glm::dmat4& view) {
    const glm::dvec4 object(glm::dvec3(vertex.position), 1.0);
    const glm::dvec4 world = model * object;
    // The inverse transpose keeps normals perpendicular under non-uniform scale.
    const glm::dvec3 worldNormal =
        glm::transpose(glm::inverse(glm::dmat3(model))) * glm::dvec3(vertex.normal);
    ShadedVertex shaded;
    shaded.surface.objectPosition = object;
    shaded.surface.eyePosition = view * world;
    shaded.surface.eyeNormal = glm::dmat3(view) * worldNormal;
    shaded.surface.uv0 = glm::dvec2(vertex.uv0);
    shaded.surface.uv1 = glm::dvec2(vertex.uv1);
    shaded.surface.uv2 = glm::dvec2(vertex.uv2);
    shaded.surface.uv3 = glm::dvec2(vertex.uv3);
    shaded.surface.eyeToWorld = glm::transpose(glm::dmat3(view));
    shaded.worldPosition = glm::dvec3(world);
    shaded.worldNormal = worldNormal;
    shaded.color = glm::dvec4(vertex.color);
    return shaded;
}

ReferenceFragmentShader::ReferenceFragmentShader(const Technique& technique, FragmentShading shading)
    : technique_(technique), shading_(std::move(shading)), levels_(shading_.baseDir) {
    if (!shading_.imageLighting) return;
    const ReferenceImageLighting& lighting = *shading_.imageLighting;
    if (!lighting.environment || !lighting.albedoTable || lighting.environment->levelCount() < 1)
        throw Error("reference: image lighting needs a prefiltered environment and an albedo table");
    for (int level = 0; level < lighting.environment->levelCount(); ++level) {
        std::array<Image, 6>& faces = prefilteredLevels_.emplace_back();
        for (std::size_t face = 0; face < 6; ++face)
            faces[face] = lighting.environment->faces[face][static_cast<std::size_t>(level)];
    }
}

glm::dvec4 ReferenceFragmentShader::shade(const FragmentSite& site) {
    return chain(technique_.stages, technique_.primary, site);
}

glm::dvec4 ReferenceFragmentShader::shadePass(const ExtraPass& pass, const FragmentSite& site) {
    return chain(pass.stages, pass.primary, site);
}

glm::dvec4 ReferenceFragmentShader::chain(const std::vector<Stage>& stages, PrimaryColor primary,
                                          const FragmentSite& site) {
    std::vector<glm::dvec4> values;
    values.reserve(stages.size());
    for (const auto& stage : stages)
        values.push_back(textureValue(stage, site));
    if (!shading_.imageLighting)
        return referenceCombineChain(stages, values, primaryColor(primary, site), shading_.quantizeBits,
                                     nullptr, technique_.valueRange);
    if (technique_.bump.variant != BumpVariant::None)
        throw Error("reference: image lighting at a bumped normal is not modelled here");
    const glm::dvec3 position = interpolate(site, site.centre).worldPosition;
    const FragmentImageLighting lighting(*shading_.imageLighting, prefilteredLevels_, shadingNormal(site),
                                         shading_.eye - position, position,
                                         technique_.lightModel.punctualLights);
    return referenceCombineChain(stages, values, primaryColor(primary, site), shading_.quantizeBits,
                                 &lighting, technique_.valueRange);
}

glm::dvec4 ReferenceFragmentShader::primaryColor(PrimaryColor primary, const FragmentSite& site) const {
    const PrimaryColorInfo info = primaryColorInfo(primary);
    // Two-sided lighting lights a back face with its normal turned around; COLOR_MATERIAL takes the diffuse
    // colour from the vertex colour (at the vertex per vertex, interpolated per pixel).
    auto lit = [&](const ShadedVertex& at, const glm::dvec3& normal) {
        const glm::dvec4 diffuse =
            technique_.material.colorMaterial ? at.color : glm::dvec4(technique_.material.diffuse);
        return referenceLitColor(technique_.material, shading_.light, shading_.eye, at.worldPosition, normal,
                                 info, diffuse);
    };
    if (primary == PrimaryColor::VertexColor) return interpolate(site, site.centre).color;
    // Bump mapping changes the normal of every per-pixel primary; rather than a silently unbumped reference,
    // an error (bump tests compare SURFACE_NORMAL renders with reference_bump.hpp instead).
    if (technique_.bump.variant != BumpVariant::None &&
        (primary == PrimaryColor::SurfaceNormal || (info.lit && !info.perVertex)))
        throw Error("reference: bump mapping is not modelled here; bump tests compare the SURFACE_NORMAL "
                    "image with the analytic normal of the bumped surface (reference_bump.hpp)");
    if (primary == PrimaryColor::SurfaceNormal) return glm::dvec4(0.5 * shadingNormal(site) + 0.5, 1.0);
    if (primary == PrimaryColor::SurfacePosition)
        return glm::dvec4(interpolate(site, site.centre).worldPosition, 1.0);
    if (primary == PrimaryColor::SurfaceTexCoord0 || primary == PrimaryColor::SurfaceTexCoord1) {
        const ReferenceVertex surface = interpolate(site, site.centre).surface;
        const glm::dvec2 uv = primary == PrimaryColor::SurfaceTexCoord0 ? surface.uv0 : surface.uv1;
        return glm::dvec4(glm::fract(uv), 0.0, 1.0);
    }
    if (!info.lit) return glm::dvec4(technique_.material.diffuse);
    if (info.perVertex) { // Gouraud: lit at the vertices (on the fragment's side), the colours interpolated
        const double side = normalSide(technique_, site);
        const auto& v = site.vertices;
        return interpolate(std::array{lit(*v[0], side * v[0]->worldNormal),
                                      lit(*v[1], side * v[1]->worldNormal),
                                      lit(*v[2], side * v[2]->worldNormal)},
                           site.centre);
    }
    const ShadedVertex centre = interpolate(site, site.centre);
    return lit(centre, shadingNormal(site));
}

// The shader's shadingNormal() unbumped: the interpolated normal, or where it has no usable length the
// triangle's own normal on the viewer's side.
glm::dvec3 ReferenceFragmentShader::shadingNormal(const FragmentSite& site) const {
    const glm::dvec3 normal = normalSide(technique_, site) * interpolate(site, site.centre).worldNormal;
    const double lengthSquared = glm::dot(normal, normal);
    if (lengthSquared > 1e-30 && lengthSquared < 1e30) return normal / std::sqrt(lengthSquared);
    const auto& v = site.vertices;
    glm::dvec3 face =
        glm::cross(v[1]->worldPosition - v[0]->worldPosition, v[2]->worldPosition - v[0]->worldPosition);
    face = glm::length(face) > 0.0 ? glm::normalize(face) : glm::dvec3(0.0, 0.0, 1.0);
    return glm::dot(face, shading_.eye - v[0]->worldPosition) < 0.0 ? -face : face;
}

glm::dvec4 ReferenceFragmentShader::textureValue(const Stage& stage, const FragmentSite& site) {
    // Texel values enter the stages clamped to [0, 1], as the generated shaders take them (with UNBOUNDED
    // values, the colour only kept non-negative).
    if (technique_.valueRange == ValueRange::Unbounded)
        return glm::clamp(sampledValue(stage, site), glm::dvec4(0.0), glm::dvec4(1e30, 1e30, 1e30, 1.0));
    return glm::clamp(sampledValue(stage, site), 0.0, 1.0);
}

glm::dvec4 ReferenceFragmentShader::sampledValue(const Stage& stage, const FragmentSite& site) {
    if (stage.texture.kind == TextureSource::Kind::Pass) {
        for (const auto& pass : technique_.passes) {
            if (pass.name != stage.texture.pass) continue;
            if (pass.target == PassTarget::SameFragment) return chain(pass.stages, pass.primary, site);
            // A cube map is indexed by the direction (s, t, r) after the texture matrix; q only scales it.
            if (stage.sampler.minFilter != stage.sampler.magFilter)
                throw Error("reference: stage reading cube map \"" + pass.name +
                            "\" needs one filter for minification and magnification (the reference does not "
                            "model the cube level of detail)");
            const glm::dvec4 c = coordinate(stage, site, site.centre);
            const auto value = sampleReferenceCube(cubeFaces(pass), stage.sampler.magFilter, glm::dvec3(c));
            return {value[0], value[1], value[2], value[3]};
        }
        return glm::dvec4(0.0);
    }
    if (stage.texture.kind == TextureSource::Kind::Environment &&
        stage.texture.environment.map == EnvironmentMapKind::Cube) {
        if (stage.sampler.minFilter != stage.sampler.magFilter || stage.texture.mipmaps)
            throw Error("reference: an environment cube map is modelled with one filter and no mip levels");
        const glm::dvec4 c = coordinate(stage, site, site.centre);
        const auto value =
            sampleReferenceCube(environmentCube(stage.texture), stage.sampler.magFilter, glm::dvec3(c));
        return {value[0], value[1], value[2], value[3]};
    }
    const auto& levels = levels_.levelsOf(stage.texture);
    auto projected = [](const glm::dvec4& c) { return glm::dvec2(c) / c.w; };
    const glm::dvec2 st = projected(coordinate(stage, site, site.centre));
    // The footprint of one pixel: differences to the neighbouring pixel centres, as the device takes them.
    glm::dvec2 dx = projected(coordinate(stage, site, site.right)) - st;
    glm::dvec2 dy = projected(coordinate(stage, site, site.below)) - st;
    if (stage.texCoord.source == TexCoordSource::EnvironmentLatLong) { // the shaders' own gradients
        dx = latLongGradient(st, dx);
        dy = latLongGradient(st, dy);
    }
    const double lod = referenceLod(dx.x, dx.y, dy.x, dy.y, levels[0].width, levels[0].height);
    const auto linear = sampleReferenceMip(levels, stage.sampler, st.x, st.y, lod);
    const auto value = applyBaseFormat(stage.texture.baseFormat, linear);
    return {value[0], value[1], value[2], value[3]};
}

// The stage's (s, t, r, q) after the texture matrix, before any projective division.
glm::dvec4 ReferenceFragmentShader::coordinate(const Stage& stage, const FragmentSite& site,
                                               const glm::dvec3& weights) const {
    const auto& texCoord = stage.texCoord;
    const auto& v = site.vertices;
    // Per-vertex texgen is the vertex shader's output vTexCoordN, interpolated; per-pixel texgen (and the
    // UV sets, for which both are the same) evaluates the interpolated varyings.
    const glm::dvec4 c =
        generatesCoordinates(texCoord) && texCoord.evaluation == Evaluation::PerVertex
            ? interpolate(std::array{texCoordAt(texCoord, v[0]->surface), texCoordAt(texCoord, v[1]->surface),
                                     texCoordAt(texCoord, v[2]->surface)},
                          weights)
            : texCoordAt(texCoord, interpolate(site, weights).surface);
    return glm::dmat4(stage.textureMatrix) * c;
}

// An ENVIRONMENT cube map's six faces, made as the renderer makes them (environmentImagesOf).
const std::array<Image, 6>& ReferenceFragmentShader::environmentCube(const TextureSource& source) {
    if (auto found = environmentCubes_.find(&source); found != environmentCubes_.end()) return found->second;
    EnvironmentImages map = environmentImagesOf(source, shading_.baseDir);
    if (map.layers.size() != 6) throw Error("reference: an environment cube map has six faces");
    std::array<Image, 6> faces;
    for (std::size_t face = 0; face < 6; ++face)
        faces[face] = std::move(map.layers[face]);
    return environmentCubes_.emplace(&source, std::move(faces)).first->second;
}

// The cube map a cube-map pass renders: at every texel centre of every face, the pass's chain shaded on the
// capture box as the face's camera sees it (the face's eye space, lighting from the centre), then stored
// at the plan's intermediate precision. Each face is drawn straight on, so perspective-correct weights on
// the box are the affine ones of the face coordinate.
const std::array<Image, 6>& ReferenceFragmentShader::cubeFaces(const ExtraPass& pass) {
    if (auto found = cubes_.find(pass.name); found != cubes_.end()) return found->second;
    Technique chainOnly = technique_;
    chainOnly.stages = pass.stages;
    chainOnly.primary = pass.primary;
    FragmentShading shading = shading_;
    shading.eye = glm::dvec3(pass.cube.center);
    shading.quantizeBits.reset(); // the cube pass is one fused shader: only its result is stored
    ReferenceFragmentShader faceShader(chainOnly, shading);

    const MeshData box = makeCubeCaptureBox();
    const glm::dmat4 model = glm::translate(glm::dmat4(1.0), glm::dvec3(pass.cube.center));
    const int size = static_cast<int>(pass.cube.size);
    const double texel = 1.0 / size;
    std::array<Image, 6> faces;
    for (int face = 0; face < 6; ++face) {
        const glm::dmat4 view(cubeFaceView(face, pass.cube.center));
        std::array<ShadedVertex, 4> corners;
        for (std::size_t v = 0; v < 4; ++v)
            corners[v] = shadeVertex(box.vertices[4 * static_cast<std::size_t>(face) + v], model, view);
        auto& image = faces[static_cast<std::size_t>(face)];
        image = Image(size, size, 4, ColorSpace::Linear, Precision::F32);
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const double s = (i + 0.5) * texel, t = (j + 0.5) * texel;
                // makeCubeCaptureBox: corners (0,0) (1,0) (1,1) (0,1) as triangles 0 1 2 and 0 2 3.
                const bool lower = s >= t;
                const FragmentSite site{
                    .vertices =
                        lower ? std::array<const ShadedVertex*, 3>{&corners[0], &corners[1], &corners[2]}
                              : std::array<const ShadedVertex*, 3>{&corners[0], &corners[2], &corners[3]},
                    .centre = lower ? glm::dvec3(1 - s, s - t, t) : glm::dvec3(1 - t, s, t - s),
                    .right = lower ? glm::dvec3(1 - s - texel, s + texel - t, t)
                                   : glm::dvec3(1 - t, s + texel, t - s - texel),
                    .below = lower ? glm::dvec3(1 - s, s - t - texel, t + texel)
                                   : glm::dvec3(1 - t - texel, s, t + texel - s)};
                const glm::dvec4 color = faceShader.shade(site);
                for (int c = 0; c < 4; ++c)
                    image.at(i, j, c) = static_cast<float>(stored(color[c], shading_.cubeStorage));
            }
    }
    return cubes_.emplace(pass.name, std::move(faces)).first->second;
}

} // namespace texgraph
