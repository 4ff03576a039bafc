#include "texgraph/bump.hpp"
#include "texgraph/environment_sources.hpp"
#include "texgraph/error.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/procedural.hpp"
#include "texgraph/texture_source_images.hpp"

namespace texgraph {
namespace {

// A file path as written in a technique: relative to the technique file's folder unless absolute.
std::filesystem::path resolved(const std::string& path, const std::filesystem::path& baseDir) {
    const std::filesystem::path file = path;
    return file.is_absolute() || baseDir.empty() ? file : baseDir / file;
}

} // namespace

EnvironmentImages environmentImagesOf(const TextureSource& source, const std::filesystem::path& baseDir) {
    if (source.kind != TextureSource::Kind::Environment) throw Error("the texture is not an environment map");
    const EnvironmentSource& environment = source.environment;
    return makeEnvironment(environment.map, environment.size, environment.from,
                           resolved(source.path, baseDir));
}

Image loadTextureSourceImage(const TextureSource& source, const std::filesystem::path& baseDir,
                             const SuppliedImages* supplied) {
    switch (source.kind) {
    case TextureSource::Kind::Supplied: {
        const auto found = supplied ? supplied->find(source.path) : SuppliedImages::const_iterator{};
        if (!supplied || found == supplied->end() || !found->second)
            throw Error("the image \"" + source.path + "\" was not supplied");
        Image image = *found->second;
        image.colorSpace = source.colorSpace; // colour (sRGB) or data, as the stage reads it
        return image;
    }
    case TextureSource::Kind::File: {
        return readImage(resolved(source.path, baseDir), source.colorSpace);
    }
    case TextureSource::Kind::Procedural: {
        const auto& p = source.procedural;
        const Rgba a{p.colorA.r, p.colorA.g, p.colorA.b, p.colorA.a};
        const Rgba b{p.colorB.r, p.colorB.g, p.colorB.b, p.colorB.a};
        if (p.kind == ProceduralKind::SineBumps)
            return makeSineBumps(p.size, p.cells); // a height: linear data
        Image image = p.kind == ProceduralKind::Checker   ? makeChecker(p.size, p.cells, a, b)
                      : p.kind == ProceduralKind::Bricks  ? makeBricks(p.size, p.cells, a, b)
                      : p.kind == ProceduralKind::Foliage ? makeFoliage(p.size, p.cells, a, b, p.seed)
                                                          : makeNoise(p.size, p.cells, p.seed);
        // The generators make colour (sRGB) images; as data the same values are read linearly.
        image.colorSpace = source.colorSpace;
        return image;
    }
    case TextureSource::Kind::Environment:
        if (source.environment.map == EnvironmentMapKind::Cube)
            throw Error("an environment cube map is six faces, not one image");
        return environmentImagesOf(source, baseDir)
            .layers.at(static_cast<std::size_t>(source.environment.layer));
    case TextureSource::Kind::Pass:
        break;
    }
    throw Error("a pass result is not an image file");
}

} // namespace texgraph
