#include "texgraph/prelight.hpp"

#include "texgraph/error.hpp"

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
