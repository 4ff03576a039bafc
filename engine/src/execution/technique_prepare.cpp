// TechniqueRenderer::prepare: a plan's passes resolved once into what a frame records.
#include "prepared_technique.hpp"
#include "shaders/technique_interface.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/sampler_cache.hpp"
#include "vulkan_state.hpp"

#include <map>

namespace texgraph {
namespace {

bool readsSceneEnvironment(const TextureSource& source) {
    return source.kind == TextureSource::Kind::Environment &&
           source.environment.from == EnvironmentOrigin::Scene;
}

const CubeCapture& cubeCapture(const Technique& technique, const PlanTarget& target) {
    for (const auto& extra : technique.passes)
        if (extra.name == target.pass && extra.target == PassTarget::CubeMap) return extra.cube;
    throw Error("plan: \"" + target.pass + "\" is not a cube-map pass of technique \"" + technique.name +
                "\"");
}

// The pool target of each plan target (nullptr for the output). Output-sized intermediates share slot 0's
// depth buffer, which is the accumulation's: the plan says every scratch and pass result tests against it.
std::vector<const RenderTarget*> poolTargets(const Plan& plan, const RenderTargetDesc& output,
                                             TechniqueRenderer::Resources& resources) {
    const TargetFormat format = targetFormatFor(plan.intermediate);
    std::vector<const RenderTarget*> physical(plan.targets.size(), nullptr);
    std::uint32_t nextSlot = 1;
    std::map<std::uint32_t, std::uint32_t> nextCubeSlot;
    const auto accumulation = plan.findTarget(PlanTarget::Kind::Accumulation);
    for (std::size_t t = 0; t < plan.targets.size(); ++t) {
        const PlanTarget& target = plan.targets[t];
        IntermediateKey key{.width = output.width, .height = output.height, .format = format};
        switch (target.kind) {
        case PlanTarget::Kind::Output:
            continue;
        case PlanTarget::Kind::Accumulation:
            key.slot = 0;
            break;
        case PlanTarget::Kind::Scratch:
        case PlanTarget::Kind::PassResult:
            if (target.depthFrom != accumulation)
                throw Error("plan \"" + plan.technique + "\": target " + std::string(targetName(target)) +
                            " must share the accumulation's depth");
            key.slot = nextSlot++;
            break;
        case PlanTarget::Kind::CubeMap:
            key = {.width = target.cubeSize,
                   .height = target.cubeSize,
                   .format = format,
                   .cube = true,
                   .slot = nextCubeSlot[target.cubeSize]++};
            break;
        }
        physical[t] = &resources.intermediate(key);
    }
    return physical;
}

} // namespace

PreparedTechnique TechniqueRenderer::prepare(const Plan& plan, const Technique& technique,
                                             const RenderTargetDesc& output,
                                             const std::filesystem::path& baseDir) {
    Resources& resources = *resources_;
    const Context& context = *resources.context;
    auto state = std::make_unique<PreparedTechnique::State>(
        PreparedTechnique::State{.plan = plan, .technique = technique, .output = output, .baseDir = baseDir});
    const Plan& p = state->plan;
    const Technique& t = state->technique;
    if (t.displacement.tessellationLevel > 0 && !context.capabilities().tessellation)
        throw Error("technique \"" + t.name + "\": displacement by tessellation, which the device " +
                    context.capabilities().deviceName + " does not have");

    std::vector<const RenderTarget*> physical = poolTargets(p, output, resources);
    auto makeFrameBlock = [&] {
        ++resources.counters.uniformBuffers;
        return GpuBuffer::create(context, sizeof(FrameBlock), vk::BufferUsageFlagBits::eUniformBuffer, true);
    };
    state->frameBlocks.push_back(makeFrameBlock());
    const vk::Sampler readSampler = *resources.samplers->get(SamplerDesc::nearest(Wrap::ClampToEdge));
    auto image = [](vk::Sampler sampler, vk::ImageView view) {
        return vk::DescriptorImageInfo{
            .sampler = sampler, .imageView = view, .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
    };
    for (const PlanPass& pass : p.passes) {
        PreparedPass prepared{.pass = &pass, .generated = generatePass(t, p, pass)};
        const GeneratedPass& generated = prepared.generated;
        prepared.variant = &resources.variantFor(generated);
        prepared.target = physical.at(pass.target);
        const RenderTargetDesc& targetDesc = prepared.target ? prepared.target->desc() : output;
        prepared.cube = p.kindOf(pass) == PlanTarget::Kind::CubeMap;
        prepared.pipelineKey = PipelineKey{.variant = prepared.variant,
                                           .colorFormat = vulkanFormat(targetDesc.format),
                                           .samples = targetDesc.samples,
                                           .depth = targetDesc.depth,
                                           .blend = pass.blend,
                                           .depthTest = pass.depth,
                                           .mirrored = prepared.cube,
                                           .alphaToCoverage = pass.alphaToCoverage,
                                           .cull = t.cull};
        // The pipeline most frames use, made now so that its errors are the preparation's; a cube-face frame
        // of a non-cube pass makes its mirrored twin on first use.
        prepared.pipelines[prepared.cube ? 1 : 0] = &resources.pipelineFor(prepared.pipelineKey, generated);
        ++resources.counters.uniformBuffers;
        prepared.uniforms =
            GpuBuffer::create(context, sizeof(PassBlock), vk::BufferUsageFlagBits::eUniformBuffer, true);
        if (prepared.cube) {
            prepared.cubeFrames = static_cast<int>(state->frameBlocks.size());
            prepared.cubeCenter = cubeCapture(t, p.targetOf(pass)).center;
            for (int face = 0; face < 6; ++face)
                state->frameBlocks.push_back(makeFrameBlock());
            resources.cubeCaptureBox();
        }

        for (int slot : generated.unitSlots) {
            const auto& stageSlot = generated.slots[static_cast<std::size_t>(slot)];
            const Stage& stage = chainStages(t, stageSlot.chain)[static_cast<std::size_t>(stageSlot.stage)];
            SamplerDesc sampler = stage.sampler;
            vk::ImageView view;
            if (readsCubeMap(t, stage.texture)) {
                const auto cube = p.findTarget(PlanTarget::Kind::CubeMap, stage.texture.pass);
                if (!cube)
                    throw Error("plan: cube map \"" + stage.texture.pass + "\" is read before it is made");
                view = *physical.at(*cube)->sampledView();
            } else if (readsSceneEnvironment(stage.texture)) {
                prepared.sceneImages.emplace_back(prepared.images.size(), &stage.texture);
            } else {
                const Texture& texture = resources.textureFor(stage.texture, baseDir);
                view = *texture.view();
                // The border as OpenGL converts it to the base format, in the channels the view reads.
                sampler.borderColor = texture.borderColorForView(sampler.borderColor);
            }
            prepared.images.push_back(image(*resources.samplers->get(sampler), view));
        }
        for (const TargetId read : generated.reads)
            prepared.images.push_back(image(readSampler, *physical.at(read)->sampledView()));
        if (generated.readsBumpMap && t.bump.variant == BumpVariant::SuppliedNormalMap) {
            TextureSource normals = t.bump.normalMap; // read as stored: a vector, not a colour
            normals.baseFormat = BaseFormat::Rgba;
            normals.colorSpace = ColorSpace::Linear;
            prepared.bumpRange = t.bump.scale;
            prepared.images.push_back(image(*resources.samplers->get(t.bump.sampler),
                                            *resources.textureFor(normals, baseDir).view()));
        } else if (generated.readsBumpMap) {
            const BumpTexture& bump = resources.bumpTextureFor(t.bump, baseDir);
            prepared.bumpRange = bump.range;
            prepared.images.push_back(image(*resources.samplers->get(t.bump.sampler), *bump.texture.view()));
        }
        if (generated.readsDisplacementMap) {
            TextureSource height = t.displacement.height;
            height.baseFormat = BaseFormat::Luminance; // the height in the first channel, as stored
            height.mipmaps = false;                    // the evaluation shader reads level 0
            prepared.images.push_back(image(*resources.samplers->get(t.displacement.sampler),
                                            *resources.textureFor(height, baseDir).view()));
        }
        if (generated.readsImageLighting) { // views are the frame's
            prepared.imageLightingImages = prepared.images.size();
            prepared.images.push_back(
                image(*resources.samplers->get(SamplerDesc::trilinear(Wrap::ClampToEdge)), vk::ImageView{}));
            prepared.images.push_back(
                image(*resources.samplers->get(SamplerDesc::bilinear(Wrap::ClampToEdge)), vk::ImageView{}));
        }
        // A pass that leaves its result in the scratch target for `copyScratchTo`: the two swap roles from
        // here on, which is the copy without copying (they share one depth buffer and the same size).
        if (pass.copyScratchTo) std::swap(physical.at(pass.target), physical.at(*pass.copyScratchTo));
        state->passes.push_back(std::move(prepared));
    }

    // Descriptor writes point into the passes' own storage, which no longer moves.
    for (PreparedPass& prepared : state->passes) {
        const auto frameBlock = [&](std::size_t index) {
            return vk::DescriptorBufferInfo{.buffer = *state->frameBlocks[index].buffer,
                                            .range = sizeof(FrameBlock)};
        };
        if (prepared.cube)
            for (int face = 0; face < 6; ++face)
                prepared.frameInfos.push_back(
                    frameBlock(static_cast<std::size_t>(prepared.cubeFrames + face)));
        else
            prepared.frameInfos.push_back(frameBlock(0));
        prepared.passInfo =
            vk::DescriptorBufferInfo{.buffer = *prepared.uniforms.buffer, .range = sizeof(PassBlock)};
        prepared.writes.push_back({.dstBinding = 0,
                                   .descriptorCount = 1,
                                   .descriptorType = vk::DescriptorType::eUniformBuffer,
                                   .pBufferInfo = &prepared.frameInfos[0]});
        prepared.writes.push_back({.dstBinding = 1,
                                   .descriptorCount = 1,
                                   .descriptorType = vk::DescriptorType::eUniformBuffer,
                                   .pBufferInfo = &prepared.passInfo});
        for (std::size_t i = 0; i < prepared.images.size(); ++i)
            prepared.writes.push_back({.dstBinding = static_cast<std::uint32_t>(kFirstUnitBinding + i),
                                       .descriptorCount = 1,
                                       .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                                       .pImageInfo = &prepared.images[i]});
    }
    ++resources.counters.preparations;
    return PreparedTechnique(std::move(state));
}

} // namespace texgraph
