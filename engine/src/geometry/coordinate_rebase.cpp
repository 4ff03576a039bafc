#include "texgraph/coordinate_rebase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace texgraph {

namespace {

bool wraps(Wrap wrap) {
    return wrap == Wrap::Repeat || wrap == Wrap::MirroredRepeat;
}

// The even integer nearest `x`: a shift both REPEAT (period 1) and MIRRORED_REPEAT (period 2) ignore.
double evenIntegerNear(double x) {
    return std::isfinite(x) ? 2.0 * std::round(x / 2.0) : 0.0;
}

// The UV set a stage reads as it is, or -1 where any of its coordinates is generated.
int uvSetOf(const TexCoordDesc& texCoord) {
    return generatesCoordinates(texCoord) ? -1 : uvSetOf(texCoord.source);
}

bool readsCoordinates(const TextureSource& texture) {
    return texture.kind != TextureSource::Kind::Pass;
}

bool affine(const glm::mat4& m) {
    return m[0][3] == 0.0f && m[1][3] == 0.0f && m[2][3] == 0.0f && m[3][3] == 1.0f;
}

// The chains that draw the mesh: the main one and the extra passes over the same geometry.
std::vector<std::vector<Stage>*> meshChains(Technique& technique) {
    std::vector<std::vector<Stage>*> chains{&technique.stages};
    for (ExtraPass& pass : technique.passes)
        if (pass.target != PassTarget::CubeMap) chains.push_back(&pass.stages);
    return chains;
}

} // namespace

bool CoordinateRebase::changesAnything() const {
    const bool uvMoves =
        std::any_of(uvShift.begin(), uvShift.end(), [](const glm::dvec2& k) { return k != glm::dvec2(0.0); });
    return uvMoves || std::any_of(translationDropped.begin(), translationDropped.end(),
                                  [](const glm::dvec2& d) { return d != glm::dvec2(0.0); });
}

CoordinateRebase planCoordinateRebase(const Technique& technique, const MeshData& mesh) {
    CoordinateRebase plan;
    // The middle of each UV set's range, in double.
    for (int set = 0; set < kUvSets; ++set) {
        glm::dvec2 low(std::numeric_limits<double>::infinity()),
            high(-std::numeric_limits<double>::infinity());
        for (const Vertex& v : mesh.vertices) {
            const glm::dvec2 uv(uvSet(v, set));
            if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) continue;
            low = glm::min(low, uv);
            high = glm::max(high, uv);
        }
        if (!(low.x <= high.x)) continue; // no finite coordinates
        const glm::dvec2 middle = 0.5 * (low + high);
        plan.uvShift[static_cast<std::size_t>(set)] = {evenIntegerNear(middle.x), evenIntegerNear(middle.y)};
    }
    // UV0 also places the bump and displacement maps, which no texture matrix compensates: move it only along
    // the axes their samplers wrap.
    auto keepAxes = [&](const SamplerDesc& sampler, const std::string& what) {
        for (int axis = 0; axis < 2; ++axis) {
            const Wrap wrap = axis == 0 ? sampler.wrapU : sampler.wrapV;
            if (!wraps(wrap) && plan.uvShift[0][axis] != 0.0) {
                plan.uvShift[0][axis] = 0.0;
                plan.notes.push_back("uv0 stays along " + std::string(axis == 0 ? "u" : "v") + ": the " +
                                     what + " map clamps there");
            }
        }
    };
    if (technique.bump.variant != BumpVariant::None) keepAxes(technique.bump.sampler, "bump");
    if (technique.displacement.tessellationLevel > 0)
        keepAxes(technique.displacement.sampler, "displacement");
    for (int set = 0; set < kUvSets; ++set)
        if (plan.uvShift[static_cast<std::size_t>(set)] != glm::dvec2(0.0))
            plan.notes.push_back("uv" + std::to_string(set) + " moves by (" +
                                 std::to_string(plan.uvShift[static_cast<std::size_t>(set)].x) + ", " +
                                 std::to_string(plan.uvShift[static_cast<std::size_t>(set)].y) + ")");

    // Each stage's translation after it takes the shift in, and the part of it that can be dropped.
    Technique copy = technique;
    int index = 0;
    for (std::vector<Stage>* chain : meshChains(copy))
        for (const Stage& stage : *chain) {
            glm::dvec2 dropped(0.0);
            const int set = uvSetOf(stage.texCoord);
            const glm::dmat4 m(stage.textureMatrix);
            if (readsCoordinates(stage.texture) && set >= 0 && affine(stage.textureMatrix)) {
                const glm::dvec2 k = plan.uvShift[static_cast<std::size_t>(set)];
                const glm::dvec2 translation(m[3][0] + m[0][0] * k.x + m[1][0] * k.y,
                                             m[3][1] + m[0][1] * k.x + m[1][1] * k.y);
                if (wraps(stage.sampler.wrapU)) dropped.x = evenIntegerNear(translation.x);
                if (wraps(stage.sampler.wrapV)) dropped.y = evenIntegerNear(translation.y);
            }
            if (dropped != glm::dvec2(0.0))
                plan.notes.push_back("stage " + std::to_string(index) + " drops (" +
                                     std::to_string(dropped.x) + ", " + std::to_string(dropped.y) +
                                     ") from its texture matrix's translation");
            plan.translationDropped.push_back(dropped);
            ++index;
        }
    return plan;
}

RebasedDraw rebaseCoordinates(const Technique& technique, const MeshData& mesh) {
    RebasedDraw result{.technique = technique, .mesh = mesh, .rebase = planCoordinateRebase(technique, mesh)};
    const CoordinateRebase& plan = result.rebase;
    if (!plan.changesAnything()) return result;
    for (Vertex& v : result.mesh.vertices)
        for (int set = 0; set < kUvSets; ++set)
            uvSet(v, set) =
                glm::vec2(glm::dvec2(uvSet(v, set)) - plan.uvShift[static_cast<std::size_t>(set)]);
    std::size_t index = 0;
    for (std::vector<Stage>* chain : meshChains(result.technique))
        for (Stage& stage : *chain) {
            const glm::dvec2 dropped = plan.translationDropped[index++];
            const int set = uvSetOf(stage.texCoord);
            if (set < 0 || !readsCoordinates(stage.texture)) {
                continue; // texgen and pass reads: their coordinates do not come from the mesh's UVs
            }
            // translation += L k on every row (exactly the coordinates the shift took away), then the drop.
            glm::dmat4 m(stage.textureMatrix);
            const glm::dvec2 k = plan.uvShift[static_cast<std::size_t>(set)];
            for (int row = 0; row < 4; ++row)
                m[3][row] += m[0][row] * k.x + m[1][row] * k.y;
            m[3][0] -= dropped.x;
            m[3][1] -= dropped.y;
            stage.textureMatrix = glm::mat4(m);
        }
    return result;
}

} // namespace texgraph
