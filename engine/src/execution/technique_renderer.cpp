#include "texgraph/gpu/technique_renderer.hpp"

#include "prepared_technique.hpp"
#include "texgraph/error.hpp"

#include <algorithm>

namespace texgraph {
namespace {

// Preparations render(plan, ...) keeps: enough for every technique of a scene, few enough that a caller
// changing a technique every frame (who should prepare it once instead) cannot grow memory without bound.
constexpr std::size_t kPreparedCacheSize = 64;

} // namespace

PreparedTechnique::PreparedTechnique(std::unique_ptr<State> state) : state_(std::move(state)) {}
PreparedTechnique::PreparedTechnique(PreparedTechnique&&) noexcept = default;
PreparedTechnique& PreparedTechnique::operator=(PreparedTechnique&&) noexcept = default;
PreparedTechnique::~PreparedTechnique() = default;

const Plan& PreparedTechnique::plan() const {
    return state_->plan;
}

bool PreparedTechnique::drawsOnlyIntoOutput() const {
    return std::all_of(state_->passes.begin(), state_->passes.end(),
                       [](const PreparedPass& pass) { return pass.target == nullptr && !pass.cube; });
}

const RenderTargetDesc& PreparedTechnique::output() const {
    return state_->output;
}

TechniqueRenderer::TechniqueRenderer(const Context& context, ShaderCompiler& shaders, SamplerCache& samplers,
                                     const PipelineCache* pipelineCache)
    : resources_(std::make_unique<Resources>(Resources{
          .context = &context, .shaders = &shaders, .samplers = &samplers, .pipelineCache = pipelineCache})) {
}

TechniqueRenderer::~TechniqueRenderer() {
    // The preparations first: they point into the renderer's textures and targets.
    if (resources_) resources_->prepared.clear();
}

TechniqueRenderer::TechniqueRenderer(TechniqueRenderer&&) noexcept = default;

void TechniqueRenderer::render(const Plan& plan, const Technique& technique,
                               std::span<const TechniqueDraw> draws, const TechniqueFrame& frame,
                               const RenderTarget& output, GpuTimer* timer,
                               const std::filesystem::path& baseDir) {
    auto& cache = resources_->prepared;
    const RenderTargetDesc& desc = output.desc();
    const auto found = std::find_if(cache.begin(), cache.end(), [&](const auto& prepared) {
        const PreparedTechnique::State& state = *prepared->state_;
        return state.output == desc && state.baseDir == baseDir && state.plan == plan &&
               state.technique == technique;
    });
    if (found == cache.end()) {
        if (cache.size() == kPreparedCacheSize) cache.pop_back();
        cache.insert(cache.begin(),
                     std::make_unique<PreparedTechnique>(prepare(plan, technique, desc, baseDir)));
    } else if (found != cache.begin()) {
        std::rotate(cache.begin(), found, found + 1); // most recent first: a scene's techniques stay near
    }
    render(*cache.front(), technique, draws, frame, output, timer);
}

void TechniqueRenderer::supplyImage(std::string name, const Image& image) {
    resources_->supplied[std::move(name)] = &image;
}

void TechniqueRenderer::supplyTexture(const TextureSource& source, Texture texture) {
    if (source.kind != TextureSource::Kind::Supplied)
        throw Error("TechniqueRenderer::supplyTexture: \"" + source.path + "\" is not a supplied image");
    const TextureKey key = Resources::keyOf(source, {});
    auto& textures = resources_->textures;
    std::erase_if(textures, [&](const auto& entry) { return entry.first == key; });
    textures.emplace_back(key, std::make_unique<Texture>(std::move(texture)));
}

std::size_t TechniqueRenderer::variantCount() const {
    return resources_->variants.size();
}

TechniqueRendererCounters TechniqueRenderer::counters() const {
    return resources_->counters;
}

std::uint32_t tessellatedVerticesPerPatch(int level) {
    // The tessellator cuts a triangle into concentric rings whose sides have L, L - 2, L - 4, ... segments; a
    // ring of side n has 3n points, and an even level ends in one centre point. Not the (L + 1)(L + 2) / 2
    // points of a barycentric grid: level 16 makes 217, not 153.
    const auto l = static_cast<std::uint32_t>(std::clamp(level, 1, 64));
    const std::uint32_t half = (l + 1) / 2;
    return l % 2 == 0 ? 3 * half * (half + 1) + 1 : 3 * half * half;
}

std::uint32_t tessellatedPatchesPerDraw(int level) {
    return std::max(1u, 65536u / tessellatedVerticesPerPatch(level));
}

} // namespace texgraph
