#include "texgraph/prelight.hpp"

#include "texgraph/context.hpp"
#include "texgraph/error.hpp"
#include "texgraph/plan.hpp"
#include "texgraph/render_target.hpp"
#include "texgraph/sampler_cache.hpp"
#include "texgraph/technique_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace texgraph {
namespace {

std::string shapeProblem(const Technique& technique) {
    if (technique.stages.size() != 2) return "pre-lighting needs exactly two stages: colour, then light map";
    const Stage& color = technique.stages[0];
    const Stage& light = technique.stages[1];
    if (color.texCoord.source != TexCoordSource::Uv0) return "the colour stage must read UV0";
    if (light.texCoord.source != TexCoordSource::Uv1) return "the light-map stage must read UV1";
    if (light.mode != EnvMode::Modulate) return "the light-map stage must MODULATE";
    if (color.texture.kind == TextureSource::Kind::Pass || light.texture.kind == TextureSource::Kind::Pass)
        return "pre-lighting bakes textures, not extra passes";
    if (technique.primary != PrimaryColor::Material && technique.primary != PrimaryColor::VertexColor)
        return "a lit primary colour depends on the surface's position and normal, which UV1 space does not "
               "have";
    return {};
}

// The colour texture's repeats over a surface: the extent of its UV0 after the texture matrix.
glm::dvec2 repeatsOver(const MeshData& surface, const glm::mat4& textureMatrix) {
    glm::dvec2 low(std::numeric_limits<double>::infinity()), high(-std::numeric_limits<double>::infinity());
    for (const auto& vertex : surface.vertices) {
        const glm::dvec4 c = glm::dmat4(textureMatrix) * glm::dvec4(glm::dvec2(vertex.uv0), 0.0, 1.0);
        const glm::dvec2 st = glm::dvec2(c) / c.w;
        low = glm::min(low, st);
        high = glm::max(high, st);
    }
    return surface.vertices.empty() ? glm::dvec2(0.0) : high - low;
}

// The most colour texels one UV1 unit spans on `surface`, in any direction: per triangle, the largest
// singular value of the linear map from UV1 to UV0 (after the texture matrix). A pre-lit texture of side
// S keeps the colour's detail where S >= colorSize x that. Triangles without UV1 area are left out.
double colorTexelsPerUv1(const MeshData& surface, const glm::mat4& textureMatrix) {
    auto colorCoordinate = [&](const Vertex& vertex) {
        const glm::dvec4 c = glm::dmat4(textureMatrix) * glm::dvec4(glm::dvec2(vertex.uv0), 0.0, 1.0);
        return glm::dvec2(c) / c.w;
    };
    double largest = 0.0;
    for (std::size_t i = 0; i + 2 < surface.indices.size(); i += 3) {
        const Vertex& a = surface.vertices.at(surface.indices[i]);
        const Vertex& b = surface.vertices.at(surface.indices[i + 1]);
        const Vertex& c = surface.vertices.at(surface.indices[i + 2]);
        const glm::dmat2 light(glm::dvec2(b.uv1) - glm::dvec2(a.uv1), glm::dvec2(c.uv1) - glm::dvec2(a.uv1));
        if (std::abs(glm::determinant(light)) < 1e-12) continue;
        const glm::dvec2 ca = colorCoordinate(a);
        const glm::dmat2 color(colorCoordinate(b) - ca, colorCoordinate(c) - ca);
        const glm::dmat2 j = color * glm::inverse(light);
        // Largest eigenvalue of J^T J, in closed form for 2 x 2.
        const glm::dmat2 m = glm::transpose(j) * j;
        const double halfTrace = 0.5 * (m[0][0] + m[1][1]);
        const double det = glm::determinant(m);
        const double eigen = halfTrace + std::sqrt(std::max(0.0, halfTrace * halfTrace - det));
        if (std::isfinite(eigen)) largest = std::max(largest, std::sqrt(eigen));
    }
    return largest;
}

// Texels no triangle covered take the average of their covered 8-neighbours, ring after ring, so a chart's
// colour extends past its edge.
void dilate(Image& image, std::vector<std::uint8_t>& covered, int rings) {
    for (int ring = 0; ring < rings; ++ring) {
        std::vector<std::uint8_t> next = covered;
        Image source = image;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const auto index = static_cast<std::size_t>(y * image.width + x);
                if (covered[index]) continue;
                glm::dvec4 sum(0.0);
                int count = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = x + dx, ny = y + dy;
                        if (nx < 0 || ny < 0 || nx >= image.width || ny >= image.height) continue;
                        if (!covered[static_cast<std::size_t>(ny * image.width + nx)]) continue;
                        for (int c = 0; c < 4; ++c)
                            sum[c] += source.at(nx, ny, c);
                        ++count;
                    }
                if (count == 0) continue;
                for (int c = 0; c < 4; ++c)
                    image.at(x, y, c) = static_cast<float>(sum[c] / count);
                next[index] = 1;
            }
        covered = std::move(next);
    }
}

} // namespace

PrelightCheck checkPrelighting(const Technique& technique, std::span<const MeshData* const> surfaces,
                               std::uint32_t maxDimension) {
    PrelightCheck check;
    if (const std::string problem = shapeProblem(technique); !problem.empty()) {
        check.verdict = PrelightCheck::Verdict::Refused;
        check.reason = problem;
        return check;
    }
    check.surfacesSharingColor = static_cast<int>(surfaces.size());
    for (const MeshData* surface : surfaces)
        check.colorRepeats =
            glm::max(check.colorRepeats, repeatsOver(*surface, technique.stages[0].textureMatrix));
    // Keeping the colour's texel density over a unique UV1 layout takes its size times its repeats.
    const int colorSize = technique.stages[0].texture.kind == TextureSource::Kind::Procedural
                              ? technique.stages[0].texture.procedural.size
                              : 1024;
    const double repeats = std::max(check.colorRepeats.x, check.colorRepeats.y);
    // Over a surface whose UV1 fills the square, that is the colour's size times its repeats; over a
    // light-map atlas, where each surface has a part of the square, more.
    double density = 0.0;
    for (const MeshData* surface : surfaces)
        density = std::max(density, colorTexelsPerUv1(*surface, technique.stages[0].textureMatrix));
    check.sizeToKeepDetail = static_cast<std::uint32_t>(
        std::ceil(std::max(static_cast<double>(colorSize), colorSize * density) - 1e-6));
    std::vector<std::string> reasons;
    if (repeats > 1.0 + 1e-6)
        reasons.push_back(
            "the colour texture repeats " + std::to_string(check.colorRepeats.x).substr(0, 4) + " x " +
            std::to_string(check.colorRepeats.y).substr(0, 4) +
            " times, but a pre-lit texture must be unique over UV1: keeping the colour's detail "
            "needs " +
            std::to_string(check.sizeToKeepDetail) + " texels a side instead of " +
            std::to_string(colorSize));
    if (check.surfacesSharingColor > 1)
        reasons.push_back(std::to_string(check.surfacesSharingColor) +
                          " surfaces share the colour texture: each needs its own pre-lit copy");
    for (const auto& reason : reasons)
        check.reason += (check.reason.empty() ? "" : "; ") + reason;
    if (!reasons.empty()) check.verdict = PrelightCheck::Verdict::LessAppealing;
    if (check.sizeToKeepDetail > maxDimension) {
        check.verdict = PrelightCheck::Verdict::Refused;
        check.reason += "; that exceeds the device's " + std::to_string(maxDimension) + " texels";
    }
    return check;
}

Image renderPrelitTexture(const Context& context, ShaderCompiler& shaders, const Technique& technique,
                          const MeshData& surface, std::uint32_t size) {
    const MeshData* surfaces[] = {&surface};
    const PrelightCheck check =
        checkPrelighting(technique, surfaces, context.capabilities().maxImageDimension2D);
    if (check.verdict == PrelightCheck::Verdict::Refused)
        throw Error("pre-lighting \"" + technique.name + "\" refused: " + check.reason);
    // The surface laid out flat at its UV1: x = 2u - 1, y = 1 - 2v under the orthographic square camera puts
    // texel (u, v) of the light map at pixel (u, v) of the target, row 0 at v = 0.
    MeshData flat = surface;
    for (auto& vertex : flat.vertices) {
        vertex.position = {2.0f * vertex.uv1.x - 1.0f, 1.0f - 2.0f * vertex.uv1.y, 0.0f};
        vertex.normal = {0.0f, 0.0f, 1.0f};
    }
    // Either winding: a chart may be mirrored in UV1.
    const std::size_t triangles = flat.indices.size() / 3;
    for (std::size_t t = 0; t < triangles; ++t)
        flat.indices.insert(flat.indices.end(),
                            {flat.indices[3 * t], flat.indices[3 * t + 2], flat.indices[3 * t + 1]});
    const GpuMesh mesh(context, flat);
    SamplerCache samplers(context);
    TechniqueRenderer renderer(context, shaders, samplers);
    const RenderTarget target(context, {.width = size, .height = size, .format = TargetFormat::Rgba32F});
    const Plan plan = compile(technique, {.form = Form::MultiTexture}, context.capabilities());
    const TechniqueDraw draw{.mesh = &mesh};
    renderer.render(plan, technique, std::span(&draw, 1),
                    {.camera = Camera::orthographicOverSquare(), .clearColor = {0.0f, 0.0f, 0.0f, 0.0f}},
                    target);
    Image image = readback(context, target);
    // Alpha 0 marks texels no triangle covered (the clear); the technique's own alpha is 1 here.
    std::vector<std::uint8_t> covered(static_cast<std::size_t>(image.width) * image.height);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            covered[static_cast<std::size_t>(y * image.width + x)] = image.at(x, y, 3) > 0.0f ? 1 : 0;
    dilate(image, covered, 4);
    return image;
}

Technique prelitTechnique(const Technique& lightMapped, const std::filesystem::path& file) {
    Technique technique = lightMapped;
    technique.name = lightMapped.name + " (pre-lit)";
    Stage stage = lightMapped.stages[1];
    stage.texture = {.kind = TextureSource::Kind::File,
                     .path = file.string(),
                     .baseFormat = BaseFormat::Rgb,
                     .colorSpace = ColorSpace::Linear,
                     .mipmaps = true};
    // The colour's filtering, for the colour's detail it now carries; the light map's wrap modes, because
    // the texture lies over UV1 as the light map does (an atlas must not wrap onto its opposite edge).
    stage.sampler = lightMapped.stages[0].sampler;
    stage.sampler.wrapU = lightMapped.stages[1].sampler.wrapU;
    stage.sampler.wrapV = lightMapped.stages[1].sampler.wrapV;
    stage.sampler.wrapW = lightMapped.stages[1].sampler.wrapW;
    stage.mode = EnvMode::Replace;
    technique.stages = {stage};
    return technique;
}

} // namespace texgraph
