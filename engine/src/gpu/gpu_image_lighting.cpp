#include "texgraph/gpu/image_lighting.hpp"

namespace texgraph {

GpuImageLighting::GpuImageLighting(const Context& context, const PrefilteredEnvironment& environment)
    : prefiltered_(Texture::createCubeFromLevels(
          context, std::span<const std::vector<Image>, 6>(environment.faces.data(), 6),
          {.name = "prefiltered environment"})),
      albedoTable_(Texture::create2D(context, directionalAlbedoTable(kAlbedoTableSize, kAlbedoTableSamples),
                                     {.mipmaps = false, .name = "directional albedo"})),
      irradiance_(environment.irradiance), levelCount_(environment.levelCount()) {}

} // namespace texgraph
