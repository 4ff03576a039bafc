#include "technique/technique_validation.hpp"

#include "texgraph/combine_table.hpp"
#include "texgraph/technique_names.hpp"
#include "util/json_path.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace texgraph {
namespace {

// Reports against one file; each check gets the path of what it looks at.
class Checker {
public:
    explicit Checker(const std::string& sourceName) : sourceName_(sourceName) {}
    [[noreturn]] void fail(const std::string& path, std::string_view message) const {
        throw errorAt(sourceName_, path, message);
    }

private:
    const std::string& sourceName_;
};

std::string passNameList(const std::vector<ExtraPass>& passes) {
    if (passes.empty()) return "there are no extra passes";
    std::string list = "extra passes: ";
    for (std::size_t i = 0; i < passes.size(); ++i)
        list += (i == 0 ? "" : ", ") + passes[i].name;
    return list;
}

bool isDot3(CombineFunction function) {
    return function == CombineFunction::Dot3Rgb || function == CombineFunction::Dot3Rgba;
}

void checkChannel(const Checker& checker, const CombineChannel& channel, bool alpha, std::size_t chainStages,
                  const std::string& path) {
    if (alpha && isDot3(channel.function))
        checker.fail(memberPath(path, "function"), std::string(combineFunctionName(channel.function)) +
                                                       " is an RGB function only; COMBINE_ALPHA has no DOT3");
    if (alpha && combineFunctionInfo(channel.function).readsImageLighting)
        checker.fail(memberPath(path, "function"),
                     std::string(combineFunctionName(channel.function)) +
                         " is an RGB function only: it lights a colour, and alpha is not one");
    for (std::size_t i = 0; i < channel.sources.size(); ++i) {
        const CombineSource& source = channel.sources[i];
        if (source.kind != SourceKind::TextureUnit) continue;
        if (source.unit < 0 || static_cast<std::size_t>(source.unit) >= chainStages)
            checker.fail(elementPath(memberPath(path, "sources"), i),
                         std::string(combineSourceName(source)) + " names stage " +
                             std::to_string(source.unit) + ", but this chain has " +
                             std::to_string(chainStages) + (chainStages == 1 ? " stage" : " stages"));
    }
    if (alpha)
        for (std::size_t i = 0; i < channel.operands.size(); ++i)
            if (channel.operands[i] != Operand::SrcAlpha && channel.operands[i] != Operand::OneMinusSrcAlpha)
                checker.fail(elementPath(memberPath(path, "operands"), i),
                             "an alpha operand must be SRC_ALPHA or ONE_MINUS_SRC_ALPHA, got " +
                                 std::string(operandName(channel.operands[i])));
    if (channel.scale != 1 && channel.scale != 2 && channel.scale != 4)
        checker.fail(memberPath(path, "scale"), "must be 1, 2 or 4, got " + std::to_string(channel.scale));
}

void checkTexture(const Checker& checker, const TextureSource& texture, const std::vector<ExtraPass>& passes,
                  const std::string& path) {
    const float cutoff = texture.mipOptions.coverageCutoff;
    if (!(cutoff >= 0.0f && cutoff <= 1.0f))
        checker.fail(memberPath(path, "coverageCutoff"), "must be in [0, 1], got " + formatNumber(cutoff));
    switch (texture.kind) {
    case TextureSource::Kind::File:
        if (texture.path.empty()) checker.fail(memberPath(path, "file"), "must name an image file");
        break;
    case TextureSource::Kind::Supplied:
        if (texture.path.empty()) checker.fail(memberPath(path, "supplied"), "must name a supplied image");
        break;
    case TextureSource::Kind::Procedural: {
        const std::string procedural = memberPath(path, "procedural");
        if (texture.procedural.size < 1)
            checker.fail(memberPath(procedural, "size"),
                         "must be at least 1, got " + std::to_string(texture.procedural.size));
        if (texture.procedural.cells < 1)
            checker.fail(memberPath(procedural, "cells"),
                         "must be at least 1, got " + std::to_string(texture.procedural.cells));
        break;
    }
    case TextureSource::Kind::Environment: {
        const std::string environment = memberPath(path, "environment");
        const EnvironmentSource& source = texture.environment;
        if (source.size < 1 || source.size > 4096)
            checker.fail(memberPath(environment, "size"),
                         "must be in [1, 4096], got " + std::to_string(source.size));
        if (source.layer < 0 || source.layer >= environmentLayerCount(source.map))
            checker.fail(memberPath(environment, "layer"),
                         "must be in [0, " + std::to_string(environmentLayerCount(source.map) - 1) +
                             "] for a " + std::string(environmentMapKindName(source.map)) + " map, got " +
                             std::to_string(source.layer));
        if (source.from != EnvironmentOrigin::Procedural && source.from != EnvironmentOrigin::Scene &&
            texture.path.empty())
            checker.fail(memberPath(environment, "path"),
                         "must name the " +
                             std::string(source.from == EnvironmentOrigin::CubeFaces ? "folder" : "file") +
                             " to make the map from");
        break;
    }
    case TextureSource::Kind::Pass: {
        const auto read = std::find_if(passes.begin(), passes.end(),
                                       [&](const ExtraPass& pass) { return pass.name == texture.pass; });
        if (read == passes.end())
            checker.fail(memberPath(path, "pass"),
                         "unknown pass \"" + texture.pass + "\" (" + passNameList(passes) + ")");
        if (read->target == PassTarget::Framebuffer)
            checker.fail(memberPath(path, "pass"),
                         "pass \"" + texture.pass +
                             "\" is a FRAMEBUFFER pass: it draws into the output and "
                             "has no result a stage can read");
        break;
    }
    }
}

// Texgen per coordinate, as glTexGen allows it: SPHERE_MAP for s and t, REFLECTION_MAP and NORMAL_MAP for
// s, t and r; the coordinates left OFF come from a UV set.
void checkTexCoord(const Checker& checker, const TexCoordDesc& texCoord, const std::string& path) {
    constexpr const char* kCoordinates[] = {"s", "t", "r", "q"};
    bool generates = false;
    for (std::size_t i = 0; i < 4; ++i) {
        const TexGenMode mode = texCoord.perCoordinate[i];
        if (mode == TexGenMode::Off) continue;
        generates = true;
        const bool allowed = mode == TexGenMode::SphereMap                                        ? i < 2
                             : mode == TexGenMode::ReflectionMap || mode == TexGenMode::NormalMap ? i < 3
                                                                                                  : true;
        if (!allowed)
            checker.fail(memberPath(memberPath(path, "generate"), kCoordinates[i]),
                         std::string(texGenModeName(mode)) + " does not generate " + kCoordinates[i] +
                             " (SPHERE_MAP: s and t; REFLECTION_MAP and NORMAL_MAP: s, t and r)");
    }
    if (generates && uvSetOf(texCoord.source) < 0)
        checker.fail(memberPath(path, "source"),
                     "must be a UV set with texgen per coordinate (the coordinates left OFF come from it), "
                     "got " +
                         std::string(texCoordSourceName(texCoord.source)));
}

void checkChain(const Checker& checker, const std::vector<Stage>& stages,
                const std::vector<ExtraPass>& passes, const std::string& chainPath) {
    const std::string stagesPath = memberPath(chainPath, "stages");
    for (std::size_t i = 0; i < stages.size(); ++i) {
        const Stage& stage = stages[i];
        const std::string path = elementPath(stagesPath, i);
        checkTexture(checker, stage.texture, passes, memberPath(path, "texture"));
        checkTexCoord(checker, stage.texCoord, memberPath(path, "texCoord"));
        const float anisotropy = stage.sampler.maxAnisotropy;
        if (!(anisotropy >= 1.0f && anisotropy <= 16.0f))
            checker.fail(memberPath(memberPath(path, "sampler"), "maxAnisotropy"),
                         "must be in [1, 16], got " + formatNumber(anisotropy));
        const std::string combine = memberPath(path, "combine");
        checkChannel(checker, stage.combine.rgb, false, stages.size(), memberPath(combine, "rgb"));
        checkChannel(checker, stage.combine.alpha, true, stages.size(), memberPath(combine, "alpha"));
    }
}

void checkPassNames(const Checker& checker, const std::vector<ExtraPass>& passes) {
    for (std::size_t i = 0; i < passes.size(); ++i) {
        const std::string path = memberPath(elementPath("passes", i), "name");
        if (passes[i].name.empty()) checker.fail(path, "an extra pass needs a name");
        for (std::size_t earlier = 0; earlier < i; ++earlier)
            if (passes[earlier].name == passes[i].name)
                checker.fail(path, "duplicate pass name \"" + passes[i].name + "\" (also passes[" +
                                       std::to_string(earlier) + "])");
    }
}

// Depth-first search over "pass reads pass"; a pass met again while still on the path closes a cycle,
// reported as the names along it: "a -> b -> a". Names are known to be unique and to exist by now.
void checkPassCycles(const Checker& checker, const std::vector<ExtraPass>& passes) {
    auto indexOf = [&](const std::string& name) {
        return static_cast<std::size_t>(
            std::find_if(passes.begin(), passes.end(),
                         [&](const ExtraPass& pass) { return pass.name == name; }) -
            passes.begin());
    };
    enum class Mark { Unvisited, OnPath, Done };
    std::vector<Mark> marks(passes.size(), Mark::Unvisited);
    std::vector<std::size_t> path;
    std::function<void(std::size_t)> visit = [&](std::size_t pass) {
        marks[pass] = Mark::OnPath;
        path.push_back(pass);
        for (const Stage& stage : passes[pass].stages) {
            if (stage.texture.kind != TextureSource::Kind::Pass) continue;
            const std::size_t read = indexOf(stage.texture.pass);
            if (marks[read] == Mark::OnPath) {
                std::string cycle;
                for (auto it = std::find(path.begin(), path.end(), read); it != path.end(); ++it)
                    cycle += passes[*it].name + " -> ";
                checker.fail("passes", "cycle between extra passes: " + cycle + passes[read].name);
            }
            if (marks[read] == Mark::Unvisited) visit(read);
        }
        path.pop_back();
        marks[pass] = Mark::Done;
    };
    for (std::size_t pass = 0; pass < passes.size(); ++pass)
        if (marks[pass] == Mark::Unvisited) visit(pass);
}

// Bump mapping perturbs the normal per pixel: per-vertex lighting would evaluate the unperturbed one.
void checkBump(const Checker& checker, const Technique& technique) {
    const BumpMapping& bump = technique.bump;
    if (bump.variant == BumpVariant::None) return;
    if (bump.height.kind == TextureSource::Kind::Pass)
        checker.fail("bump.height", "must be a file or a procedural texture, not a pass");
    if (bump.variant == BumpVariant::SuppliedNormalMap && bump.normalMap.kind == TextureSource::Kind::Pass)
        checker.fail("bump.normalMap", "must be a file or a procedural texture, not a pass");
    if (!std::isfinite(bump.scale)) checker.fail("bump.scale", "must be a finite number");
    if (!(bump.normalMapUvLength > 0.0f) || !std::isfinite(bump.normalMapUvLength))
        checker.fail("bump.normalMapUvLength",
                     "must be a positive number, got " + formatNumber(bump.normalMapUvLength));
    auto checkPrimary = [&](PrimaryColor primary, const std::string& path) {
        const PrimaryColorInfo info = primaryColorInfo(primary);
        if (info.lit && info.perVertex)
            checker.fail(path, std::string(primaryColorName(primary)) +
                                   " lights at the vertices, where a bump map has no effect: use a per-pixel "
                                   "primary with bump mapping");
    };
    checkPrimary(technique.primary, "primary");
    for (std::size_t i = 0; i < technique.passes.size(); ++i)
        checkPrimary(technique.passes[i].primary, elementPath("passes", i) + ".primary");
}

void checkAlphaReference(const Checker& checker, const AlphaTest& alphaTest, const std::string& path) {
    const float reference = alphaTest.reference;
    if (!(reference >= 0.0f && reference <= 1.0f))
        checker.fail(memberPath(path, "reference"), "must be in [0, 1], got " + formatNumber(reference));
}

// Only a FRAMEBUFFER pass meets the output, so only it has an alpha test and blending of its own; on any
// other pass they would be silently ignored.
void checkPassState(const Checker& checker, const ExtraPass& pass, const std::string& path) {
    if (pass.target != PassTarget::Framebuffer) {
        if (pass.alphaTest != AlphaTest{})
            checker.fail(memberPath(path, "alphaTest"),
                         "only a FRAMEBUFFER pass has an alpha test of its own (this pass is " +
                             std::string(passTargetName(pass.target)) + ")");
        if (pass.blending != Blending{})
            checker.fail(memberPath(path, "blending"),
                         "only a FRAMEBUFFER pass has blending of its own (this pass is " +
                             std::string(passTargetName(pass.target)) + ")");
        return;
    }
    checkAlphaReference(checker, pass.alphaTest, memberPath(path, "alphaTest"));
    if (pass.alphaTest.alphaToCoverage || pass.alphaTest.sharpenCoverage)
        checker.fail(memberPath(path, "alphaTest"),
                     "alpha to coverage belongs to the technique's own alpha test, not a FRAMEBUFFER pass's");
}

void checkLight(const Checker& checker, const Light& light) {
    if (light.position.w != 0.0f && light.position.w != 1.0f)
        checker.fail("light.position", "w must be 0 (a direction towards the light) or 1 (a position), got " +
                                           formatNumber(light.position.w));
    const glm::vec3 direction(light.position);
    if (light.position.w == 0.0f && !(glm::dot(direction, direction) > 0.0f))
        checker.fail("light.position", "a direction towards the light needs a length");
    for (const auto& [name, value] :
         {std::pair{"position", glm::vec3(light.position)}, std::pair{"diffuse", light.diffuse},
          std::pair{"specular", light.specular}, std::pair{"ambient", light.ambient}})
        if (!std::isfinite(value.x) || !std::isfinite(value.y) || !std::isfinite(value.z))
            checker.fail(memberPath("light", name), "must be finite numbers");
}

} // namespace

void validateTechnique(const Technique& technique, const std::string& sourceName) {
    const Checker checker(sourceName);
    checkPassNames(checker, technique.passes);
    checkChain(checker, technique.stages, technique.passes, "");
    for (std::size_t i = 0; i < technique.passes.size(); ++i)
        checkChain(checker, technique.passes[i].stages, technique.passes, elementPath("passes", i));
    checkPassCycles(checker, technique.passes);
    for (std::size_t i = 0; i < technique.passes.size(); ++i)
        checkPassState(checker, technique.passes[i], elementPath("passes", i));
    checkAlphaReference(checker, technique.alphaTest, "alphaTest");
    if (technique.light) checkLight(checker, *technique.light);
    checkBump(checker, technique);
    const DisplacementMapping& displacement = technique.displacement;
    if (displacement.tessellationLevel < 0 || displacement.tessellationLevel > 64)
        checker.fail("displacement.tessellationLevel",
                     "must be in [0, 64], got " + std::to_string(displacement.tessellationLevel));
    if (displacement.tessellationLevel > 0 && displacement.height.kind == TextureSource::Kind::Pass)
        checker.fail("displacement.height", "must be a file or a procedural texture, not a pass");
    if (!std::isfinite(displacement.scale)) checker.fail("displacement.scale", "must be a finite number");
    if (technique.alphaTest.sharpenCoverage) {
        if (!technique.alphaTest.alphaToCoverage)
            checker.fail("alphaTest.sharpenCoverage", "needs alphaToCoverage: it shapes the coverage");
        const CompareFunction function = technique.alphaTest.function;
        if (function != CompareFunction::Greater && function != CompareFunction::GreaterOrEqual)
            checker.fail(
                "alphaTest.sharpenCoverage",
                "needs function GREATER or GEQUAL: the edge it antialiases is where alpha rises past the "
                "reference");
    }
}

} // namespace texgraph
