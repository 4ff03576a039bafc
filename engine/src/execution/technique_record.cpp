// TechniqueRenderer::render of a prepared plan: the frame's uniforms written into the prepared storage, then
// every pass recorded into the renderer's one command buffer. No shader, pipeline (past a first cube-face
// frame), target, buffer or descriptor is made here.
#include "prepared_technique.hpp"
#include "shaders/technique_interface.hpp"
#include "technique/eye_planes.hpp"
#include "texgraph/cube_faces.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/gpu_timer.hpp"
#include "texgraph/technique_names.hpp"

#include <cstring>
#include <glm/gtc/matrix_transform.hpp>

namespace texgraph {
namespace {

// Texgen planes as the shader uses them: EYE_LINEAR planes are given under `eyePlaneModelView`.
std::array<glm::vec4, 4> shaderPlanes(const TexCoordDesc& texCoord) {
    std::array<glm::vec4, 4> planes = texCoord.planes;
    if (texCoord.source != TexCoordSource::EyeLinear) return planes;
    const glm::dmat4 inverse = eyePlaneTransform(texCoord.eyePlaneModelView);
    for (auto& plane : planes)
        plane = glm::vec4(glm::dvec4(plane) * inverse); // row vector times matrix
    return planes;
}

// The frame's scene environment for a stage that reads it, checked against what the stage asks for. The
// message is only made when it is thrown: a frame allocates nothing.
vk::ImageView sceneEnvironmentView(const Technique& technique, const TextureSource& source,
                                   const TechniqueFrame& frame) {
    const EnvironmentSource& wanted = source.environment;
    const auto fail = [&](const std::string& why) {
        return Error("technique \"" + technique.name + "\": a stage reads the scene's " +
                     std::string(environmentMapKindName(wanted.map)) + " environment map, and " + why);
    };
    if (!frame.sceneEnvironment) throw fail("the frame supplies none");
    const EnvironmentView& supplied = *frame.sceneEnvironment;
    if (supplied.kind != wanted.map)
        throw fail("the frame supplies a " + std::string(environmentMapKindName(supplied.kind)) + " map");
    const std::size_t layer =
        wanted.map == EnvironmentMapKind::Cube ? 0 : static_cast<std::size_t>(wanted.layer);
    if (layer >= supplied.layers.size()) throw fail("the frame's map lacks that layer");
    return supplied.layers[layer];
}

void write(const GpuBuffer& buffer, const void* bytes, std::size_t size) {
    std::memcpy(buffer.mapped, bytes, size);
}

// Whether the frame's technique has the prepared one's shape: the same chains, so that every slot the
// prepared passes read exists. Values may differ; what they mean to the shaders is the caller's promise.
bool sameShape(const Technique& prepared, const Technique& frame) {
    if (prepared.stages.size() != frame.stages.size() || prepared.passes.size() != frame.passes.size())
        return false;
    for (std::size_t i = 0; i < prepared.passes.size(); ++i)
        if (prepared.passes[i].stages.size() != frame.passes[i].stages.size()) return false;
    return true;
}

PassBlock passBlock(const Technique& technique, const PreparedPass& prepared) {
    PassBlock block;
    const GeneratedPass& generated = prepared.generated;
    for (const int slot : generated.identityMatrixSlots) {
        const auto& [chain, stage] = generated.slots[static_cast<std::size_t>(slot)];
        if (chainStages(technique, chain)[static_cast<std::size_t>(stage)].textureMatrix != glm::mat4(1.0f))
            throw Error(
                "technique \"" + technique.name + "\": " + chain + " stage " + std::to_string(stage) +
                " was prepared with the identity texture matrix, which its shader assumes; prepare it "
                "again for another matrix");
    }
    for (std::size_t s = 0; s < generated.slots.size(); ++s) {
        const auto& slot = generated.slots[s];
        const auto& stage = chainStages(technique, slot.chain)[static_cast<std::size_t>(slot.stage)];
        block.stages[s] = StageUniforms{.textureMatrix = stage.textureMatrix,
                                        .constant = glm::clamp(stage.constant, 0.0f, 1.0f),
                                        .planes = shaderPlanes(stage.texCoord)};
    }
    block.materialDiffuse = technique.material.diffuse;
    block.materialSpecular = glm::vec4(technique.material.specular, technique.material.shininess);
    block.alphaTest = glm::vec4(chainAlphaTest(technique, prepared.pass->program.chain).reference, 0, 0, 0);
    if (generated.readsBumpMap) block.bump = glm::vec4(prepared.bumpRange, 0, 0, 0);
    if (generated.readsDisplacementMap)
        block.displacement = glm::vec4(technique.displacement.scale,
                                       static_cast<float>(technique.displacement.tessellationLevel), 0, 0);
    return block;
}

glm::vec4 blendConstant(const Technique& technique, const PlanPass& pass) {
    const std::string& chain = pass.program.chain;
    return glm::clamp(
        pass.blend.constantStage < 0
            ? chainBlending(technique, chain).constant
            : chainStages(technique, chain)[static_cast<std::size_t>(pass.blend.constantStage)].constant,
        0.0f, 1.0f);
}

} // namespace

void TechniqueRenderer::render(PreparedTechnique& preparedTechnique, const Technique& technique,
                               std::span<const TechniqueDraw> draws, const TechniqueFrame& frame,
                               const RenderTarget& output, GpuTimer* timer) {
    Resources& resources = *resources_;
    const vk::raii::CommandBuffer& cmd = resources.commands.begin(*resources.context);
    if (timer) timer->reset(cmd);
    record(preparedTechnique, technique, draws, frame, output, cmd, timer);
    resources.commands.submitAndWait(*resources.context);
}

void TechniqueRenderer::record(PreparedTechnique& preparedTechnique, const Technique& technique,
                               std::span<const TechniqueDraw> draws, const TechniqueFrame& frame,
                               const RenderTarget& output, const vk::raii::CommandBuffer& cmd,
                               GpuTimer* timer) {
    Resources& resources = *resources_;
    PreparedTechnique::State& state = *preparedTechnique.state_;
    const RenderTargetDesc& outDesc = output.desc();
    if (outDesc != state.output)
        throw Error("technique \"" + technique.name +
                    "\": rendered into a target unlike the one it was prepared for");
    if (!sameShape(state.technique, technique))
        throw Error("technique \"" + technique.name +
                    "\": its stages or passes differ from the prepared technique's");
    if (frame.insideOutputRendering && (!preparedTechnique.drawsOnlyIntoOutput() || frame.cubeFace))
        throw Error("technique \"" + technique.name +
                    "\": drawn inside the output's render pass, but its plan draws into other targets");
    if (frame.cubeFace && (!outDesc.cube || frame.cubeFace->face < 0 || frame.cubeFace->face > 5))
        throw Error("technique \"" + technique.name +
                    "\": a cube-face frame needs a cube output and a face 0 to 5");

    // Uniforms: the frame's blocks, then each pass's, written where the prepared descriptors point.
    const Light light = techniqueLight(technique, frame.light);
    // A direction is normalized once here; a position stays as given (w = 1).
    const glm::vec4 lightPosition = light.position.w == 0.0f
                                        ? glm::vec4(glm::normalize(glm::vec3(light.position)), 0.0f)
                                        : glm::vec4(glm::vec3(light.position), 1.0f);
    auto writeFrame = [&](std::size_t index, const glm::mat4& view, const glm::mat4& projection,
                          const glm::vec3& eye) {
        FrameBlock block{.viewProjection = projection * view,
                         .view = view,
                         .eyePosition = glm::vec4(eye, 1.0f),
                         .lightDirection = lightPosition,
                         .lightColor = glm::vec4(light.diffuse, 1.0f),
                         .ambientColor = glm::vec4(light.ambient, 1.0f),
                         .lightSpecular = glm::vec4(light.specular, 1.0f)};
        if (frame.imageLighting) {
            const FrameImageLighting& lighting = *frame.imageLighting;
            block.environmentFromWorld = glm::mat4(lighting.environmentFromWorld);
            for (std::size_t i = 0; i < 9; ++i)
                block.irradiance[i] = glm::vec4(lighting.lighting->irradiance()[i], 0.0f);
            block.imageLighting = {static_cast<float>(lighting.lighting->levelCount() - 1), lighting.exposure,
                                   lighting.environmentIntensity, 0.0f};
            const std::size_t count =
                std::min(lighting.punctual.size(), static_cast<std::size_t>(kMaxPunctualLights));
            for (std::size_t i = 0; i < count; ++i) {
                const PunctualLight& light = lighting.punctual[i];
                block.punctual[4 * i] = glm::vec4(light.position, static_cast<float>(light.type));
                block.punctual[4 * i + 1] = glm::vec4(light.direction, light.range);
                block.punctual[4 * i + 2] = glm::vec4(light.color * light.intensity, 0.0f);
                block.punctual[4 * i + 3] = glm::vec4(light.coneScale, light.coneOffset, 0.0f, 0.0f);
            }
            block.punctualCount.x = static_cast<float>(count);
        }
        write(state.frameBlocks[index], &block, sizeof(block));
    };
    if (frame.cubeFace)
        writeFrame(0, cubeFaceView(frame.cubeFace->face, frame.cubeFace->center),
                   cubeFaceProjection(frame.cubeFace->nearPlane, frame.cubeFace->farPlane),
                   frame.cubeFace->center);
    else if (frame.cameraMatrices)
        writeFrame(0, frame.cameraMatrices->view, frame.cameraMatrices->projection,
                   frame.cameraMatrices->eye);
    else
        writeFrame(
            0, frame.camera.view(),
            frame.camera.projection(static_cast<float>(outDesc.width) / static_cast<float>(outDesc.height)),
            frame.camera.eye);
    const bool mirroredFrame = frame.cubeFace.has_value();
    for (PreparedPass& prepared : state.passes) {
        const PassBlock block = passBlock(technique, prepared);
        write(prepared.uniforms, &block, sizeof(block));
        if (prepared.cube)
            for (int face = 0; face < 6; ++face)
                writeFrame(static_cast<std::size_t>(prepared.cubeFrames + face),
                           cubeFaceView(face, prepared.cubeCenter), cubeFaceProjection(),
                           prepared.cubeCenter);
        if (const auto index = prepared.imageLightingImages) {
            if (!frame.imageLighting || !frame.imageLighting->lighting)
                throw Error("technique \"" + technique.name +
                            "\": a METALLIC_ROUGHNESS stage reads the frame's image lighting, and the frame "
                            "supplies none");
            prepared.images[*index].imageView = *frame.imageLighting->lighting->prefiltered().view();
            prepared.images[*index + 1].imageView = *frame.imageLighting->lighting->albedoTable().view();
        }
        for (const auto& [index, source] : prepared.sceneImages)
            prepared.images[index].imageView = sceneEnvironmentView(technique, *source, frame);
        const int mirrored = prepared.cube || mirroredFrame ? 1 : 0;
        if (!prepared.pipelines[mirrored]) {
            PipelineKey key = prepared.pipelineKey;
            key.mirrored = mirrored == 1;
            prepared.pipelines[mirrored] = &resources.pipelineFor(key, prepared.generated);
        }
    }
    const std::uint32_t patchesPerDraw =
        tessellatedPatchesPerDraw_ > 0 ? tessellatedPatchesPerDraw_
                                       : tessellatedPatchesPerDraw(technique.displacement.tessellationLevel);

    bool outputCleared = !frame.clearOutput;
    for (PreparedPass& prepared : state.passes) {
        const PlanPass& pass = *prepared.pass;
        const RenderTarget& target = prepared.target ? *prepared.target : output;
        const bool inside = frame.insideOutputRendering; // the caller's render pass: no scope inside one
        const std::uint32_t scope = timer && !inside ? timer->begin(cmd, pass.name) : 0;
        bool clearColor = pass.clear, clearDepth = pass.clear;
        if (!prepared.target) {
            clearColor = clearDepth = !outputCleared;
            outputCleared = true;
        }
        const GraphicsPipeline& pipeline = *prepared.pipelines[prepared.cube || mirroredFrame ? 1 : 0];
        const glm::mat4 boxModel =
            prepared.cube ? glm::translate(glm::mat4(1.0f), prepared.cubeCenter) : glm::mat4(1.0f);
        // A cube-map pass draws all six faces; the output of a cube-face frame only its face.
        const bool outputFace = frame.cubeFace && !prepared.target;
        const std::uint32_t firstLayer = outputFace ? static_cast<std::uint32_t>(frame.cubeFace->face) : 0u;
        const std::uint32_t endLayer = prepared.cube ? target.layerCount() : firstLayer + 1;
        // Tessellated draws are split so that none makes more than 65,536 vertices: lavapipe drops patches
        // past about that, silently.
        const std::uint32_t patches = prepared.generated.readsDisplacementMap ? patchesPerDraw : 0;
        for (std::uint32_t layer = firstLayer; layer < endLayer; ++layer) {
            if (!inside) target.beginRendering(cmd, layer, frame.clearColor, clearColor, clearDepth);
            pipeline.bind(cmd);
            prepared.writes[0].pBufferInfo = &prepared.frameInfos[prepared.cube ? layer : 0];
            cmd.pushDescriptorSetKHR(vk::PipelineBindPoint::eGraphics, *pipeline.layout(), 0,
                                     prepared.writes);
            if (pass.blend.usesConstant) {
                const glm::vec4 constant = blendConstant(technique, pass);
                cmd.setBlendConstants(
                    std::array<float, 4>{constant.r, constant.g, constant.b, constant.a}.data());
            }
            auto drawMesh = [&](const GpuMesh& mesh, const glm::mat4& model) {
                cmd.pushConstants<TechniqueDrawBlock>(
                    *pipeline.layout(), vk::ShaderStageFlagBits::eAllGraphics, 0, TechniqueDrawBlock{model});
                mesh.draw(cmd, patches);
            };
            if (prepared.cube)
                drawMesh(resources.cubeCaptureBox(), boxModel);
            else
                for (const auto& draw : draws)
                    drawMesh(*draw.mesh, draw.model);
            if (!inside) target.endRendering(cmd, layer);
        }
        if (timer && !inside) timer->end(cmd, scope);
    }
}

} // namespace texgraph
