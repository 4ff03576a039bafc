#include "texgraph/gpu/demo_scene.hpp"

#include "texgraph/gpu/engine.hpp"
#include "texgraph/gpu/gpu_timer.hpp"
#include "texgraph/gpu/textured_renderer.hpp"
#include "texgraph/procedural.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace texgraph {

DemoSceneResult renderDemoScene(Engine& engine, const DemoSceneOptions& options) {
    const Context& context = engine.context();
    const Texture bricks = Texture::create2D(
        context, makeBricks(512, 8, {0.62f, 0.25f, 0.16f, 1.0f}, {0.78f, 0.76f, 0.72f, 1.0f}),
        {.name = "bricks"});
    const Texture checker = Texture::create2D(
        context, makeChecker(256, 8, {0.95f, 0.95f, 0.92f, 1.0f}, {0.10f, 0.16f, 0.42f, 1.0f}),
        {.name = "checker"});
    const Texture noise = Texture::create2D(context, makeNoise(256, 5, 7u), {.name = "noise"});

    const GpuMesh sphere(context, makeUvSphere(1.0f, 64, 32));
    const GpuMesh unitPlane(context, makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f}));

    // Samplers chosen to show the wrap modes and filters side by side.
    SamplerDesc floorSampler = SamplerDesc::trilinear(Wrap::Repeat);
    floorSampler.maxAnisotropy = std::min(8.0f, context.capabilities().maxSamplerAnisotropy);
    const SamplerDesc nearestRepeat = SamplerDesc::nearest(Wrap::Repeat);
    const SamplerDesc mirrored = SamplerDesc::trilinear(Wrap::MirroredRepeat);
    SamplerDesc border = SamplerDesc::bilinear(Wrap::ClampToBorder);
    border.borderColor = {0.95f, 0.55f, 0.10f, 1.0f};

    const glm::mat4 identity(1.0f);
    const TexturedDraw draws[] = {
        // Floor: bricks tiled 6x with REPEAT, trilinear + anisotropic (sharp towards the horizon).
        {.mesh = &unitPlane,
         .texture = &bricks,
         .sampler = floorSampler,
         .model = glm::scale(identity, {6.0f, 6.0f, 1.0f}),
         .uvScale = {6.0f, 6.0f},
         .specular = 0.05f},
        // Left sphere: the checker with NEAREST filtering, REPEAT 4x around.
        {.mesh = &sphere,
         .texture = &checker,
         .sampler = nearestRepeat,
         .model = glm::translate(identity, {-1.7f, 0.2f, 1.0f}),
         .uvScale = {4.0f, 2.0f},
         .specular = 0.5f,
         .shininess = 48.0f},
        // Right sphere: noise with MIRRORED_REPEAT over uv in [-1, 2]: three mirrored copies around.
        {.mesh = &sphere,
         .texture = &noise,
         .sampler = mirrored,
         .model = glm::translate(identity, {1.7f, 0.2f, 1.0f}),
         .uvScale = {3.0f, 1.0f},
         .uvOffset = {-1.0f, 0.0f},
         .specular = 0.3f},
        // Back wall: the checker once in the middle of uv [-0.5, 1.5], CLAMP_TO_BORDER in orange around it,
        // bilinear (compare its soft magnified edges with the nearest sphere).
        {.mesh = &unitPlane,
         .texture = &checker,
         .sampler = border,
         .model = glm::scale(glm::rotate(glm::translate(identity, {0.0f, 3.5f, 2.0f}), glm::radians(90.0f),
                                         {1.0f, 0.0f, 0.0f}),
                             {2.0f, 2.0f, 1.0f}),
         .uvScale = {2.0f, 2.0f},
         .uvOffset = {-0.5f, -0.5f},
         .specular = 0.1f},
    };

    const TexturedScene scene{
        .camera = {.eye = {0.0f, -7.5f, 3.4f}, .target = {0.0f, 0.6f, 1.0f}, .fovYDegrees = 42.0f},
        .light = {.towardsLight = {-0.4f, -0.6f, 0.7f},
                  .color = {0.95f, 0.92f, 0.85f},
                  .ambient = {0.18f, 0.2f, 0.24f}},
        .clearColor = {0.42f, 0.55f, 0.75f, 1.0f}};

    TexturedRenderer renderer = engine.texturedRenderer();
    const RenderTarget target(context, {.width = options.width,
                                        .height = options.height,
                                        .format = TargetFormat::Rgba8Srgb,
                                        .samples = options.samples});
    GpuTimer timer(context, 1);
    renderer.render(target, scene, draws, &timer);
    return {readback(context, target), timer.results().front().milliseconds};
}

} // namespace texgraph
