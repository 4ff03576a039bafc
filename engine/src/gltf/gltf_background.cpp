// The environment behind a glTF scene, as a technique of the lecture's: an ENV_CUBE stage on a sphere
// around the eye, so that the background goes through the pass graph like everything else.
#include "gltf/material_lowering.hpp"
#include "texgraph/material_technique.hpp"

namespace texgraph {

Technique environmentBackground(const TextureSource& environment, bool blurred, float yawDegrees,
                                float scale) {
    using namespace material_lowering;
    Technique technique{.name = blurred ? "background (environment, blurred)" : "background (environment)"};
    // The map's own colour, opaque.
    Stage sky = combined(rgb(CombineFunction::Replace, kTexture), alpha(CombineFunction::Replace, kConstant),
                         glm::vec4(0, 0, 0, 1));
    sky.texture = environment;
    sky.texture.mipmaps = true;
    // ENV_CUBE indexes by the reflected eye ray. On a sphere centred on the eye that ray comes straight back,
    // -d for the view direction d, whichever way the normals face: the texture matrix turns it around, and
    // takes glTF's world (+y up) to the map's frame (+z up), as the image lighting does.
    sky.texCoord.source = TexCoordSource::EnvironmentCube;
    sky.textureMatrix = glm::mat4(-environmentFromWorld(yawDegrees));
    sky.sampler = SamplerDesc::bilinear();
    sky.sampler.mipMode = MipMode::Linear;
    // Blurred: the map's chain from its sixteenth-size level on (a 128 face reads 8 x 8 texels, filtered).
    if (blurred) sky.sampler.minLod = 4.0f;
    technique.stages.push_back(sky);
    if (scale != 1.0f) technique.stages.push_back(exposureStage(scale));
    technique.primary = PrimaryColor::Material;
    // Behind everything: drawn first, neither tested against nor writing depth, from inside the sphere.
    technique.depth = {.test = false, .write = false};
    technique.cull = CullMode::None;
    return technique;
}

} // namespace texgraph
