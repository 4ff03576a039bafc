#include "environment_option.hpp"

#include "texgraph/environment_sources.hpp"
#include "texgraph/image_io.hpp"

#include <filesystem>

namespace texgraph::program {

TextureSource environmentSource(const std::string& spec, int size) {
    using texgraph::EnvironmentOrigin;
    texgraph::TextureSource source{.kind = texgraph::TextureSource::Kind::Environment,
                                   .environment = {.map = texgraph::EnvironmentMapKind::Cube, .size = size},
                                   .colorSpace = texgraph::ColorSpace::Linear};
    if (spec == "procedural") {
        source.environment.from = EnvironmentOrigin::Procedural;
        return source;
    }
    const std::filesystem::path path(spec);
    // Absolute: a technique file's textures are read relative to its folder, this one from here.
    source.path = std::filesystem::absolute(path).string();
    if (std::filesystem::is_directory(path)) {
        source.environment.from = EnvironmentOrigin::CubeFaces;
        return source;
    }
    const auto probe = texgraph::readImage(path, texgraph::ColorSpace::Linear);
    source.environment.from =
        probe.width == 2 * probe.height ? EnvironmentOrigin::Equirectangular : EnvironmentOrigin::CubeCross;
    return source;
}

EnvironmentImages loadEnvironment(const TextureSource& source) {
    return texgraph::makeEnvironment(texgraph::EnvironmentMapKind::Cube, source.environment.size,
                                     source.environment.from, source.path);
}

} // namespace texgraph::program
