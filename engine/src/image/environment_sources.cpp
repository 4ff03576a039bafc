#include "texgraph/environment_sources.hpp"

#include "reference/reference_sampling.hpp"
#include "texgraph/error.hpp"
#include "texgraph/image_io.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <memory>
#include <optional>
#include <string_view>

namespace texgraph {
namespace {

// Linear RGBA float: 8- and 16-bit sRGB files decoded, one- and three-channel files widened, alpha 1.
Image linearRgba(const Image& image) {
    Image out(image.width, image.height, 4, ColorSpace::Linear, Precision::F32);
    const bool decode = image.colorSpace == ColorSpace::Srgb &&
                        (image.precision == Precision::U8 || image.precision == Precision::U16);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                const float value = image.at(x, y, image.channels >= 3 ? c : 0);
                out.at(x, y, c) = decode ? srgbToLinear(value) : value;
            }
            out.at(x, y, 3) = 1.0f;
        }
    return out;
}

// 8- and 16-bit files are display-encoded colour; float files (HDR, EXR) hold linear radiance.
Image readEnvironmentFile(const std::filesystem::path& path) {
    const Image encoded = readImage(path, ColorSpace::Srgb);
    if (encoded.precision != Precision::U8 && encoded.precision != Precision::U16) {
        Image linear = encoded;
        linear.colorSpace = ColorSpace::Linear;
        return linearRgba(linear);
    }
    return linearRgba(encoded);
}

constexpr std::array<const char*, 6> kFaceNames{"px", "nx", "py", "ny", "pz", "nz"};

// A cube stored in the file convention, resampled texel for texel into the map frame. The quarter turn maps
// face grids onto face grids, so one lookup at each texel centre lands on a texel centre: a copy, up to
// rounding.
EnvironmentImages intoMapFrame(const EnvironmentImages& fileCube) {
    const Radiance file = radianceOf(fileCube);
    return makeEnvironmentImages(
        EnvironmentMapKind::Cube, fileCube.layers.at(0).width,
        [&](const glm::dvec3& map) { return file(fileDirectionOfMap(map)); }, 1);
}

constexpr std::array<std::pair<EnvironmentOrigin, std::string_view>, 5> kOriginNames{{
    {EnvironmentOrigin::Procedural, "PROCEDURAL"},
    {EnvironmentOrigin::CubeFaces, "CUBE_FACES"},
    {EnvironmentOrigin::CubeCross, "CUBE_CROSS"},
    {EnvironmentOrigin::Equirectangular, "EQUIRECTANGULAR"},
    {EnvironmentOrigin::Scene, "SCENE"},
}};

} // namespace

std::string_view environmentOriginName(EnvironmentOrigin origin) {
    for (const auto& [value, name] : kOriginNames)
        if (value == origin) return name;
    return "?";
}

std::optional<EnvironmentOrigin> environmentOriginFromName(std::string_view name) {
    for (const auto& [value, text] : kOriginNames)
        if (text == name) return value;
    return std::nullopt;
}

EnvironmentImages makeEnvironment(EnvironmentMapKind kind, int size, EnvironmentOrigin origin,
                                  const std::filesystem::path& path) {
    switch (origin) {
    case EnvironmentOrigin::Procedural:
        return makeEnvironmentImages(kind, size, proceduralEnvironment);
    case EnvironmentOrigin::Equirectangular:
        return makeEnvironmentImages(kind, size, equirectangularRadiance(path));
    case EnvironmentOrigin::CubeFaces:
    case EnvironmentOrigin::CubeCross: {
        EnvironmentImages cube =
            origin == EnvironmentOrigin::CubeFaces ? loadCubeFaces(path) : loadCubeCross(path);
        if (kind == EnvironmentMapKind::Cube && cube.layers.front().width == size) return cube;
        return convertEnvironment(cube, kind, size);
    }
    case EnvironmentOrigin::Scene:
        throw Error("a SCENE environment map is rendered from the scene by the device; it has no CPU form");
    }
    throw Error("makeEnvironment: unknown origin");
}

glm::dvec3 fileDirectionOfMap(const glm::dvec3& map) {
    return {map.x, map.z, -map.y};
}
glm::dvec3 mapDirectionOfFile(const glm::dvec3& file) {
    return {file.x, -file.z, file.y};
}

Radiance radianceOf(const EnvironmentImages& map) {
    return [&map](const glm::dvec3& direction) { return sampleEnvironment(map, direction); };
}

EnvironmentImages loadCubeFaces(const std::filesystem::path& folder) {
    EnvironmentImages cube{.kind = EnvironmentMapKind::Cube, .layers = {}};
    for (const char* face : kFaceNames) {
        std::filesystem::path found;
        if (std::filesystem::is_directory(folder))
            for (const auto& entry : std::filesystem::directory_iterator(folder))
                if (entry.path().stem() == face) found = entry.path();
        if (found.empty())
            throw Error(folder.string() + ": no cube face \"" + face +
                        "\" (expected px, nx, py, ny, pz, nz images)");
        Image image = readEnvironmentFile(found);
        if (image.width != image.height)
            throw Error(found.string() + ": a cube face must be square, got " + std::to_string(image.width) +
                        "x" + std::to_string(image.height));
        if (!cube.layers.empty() && image.width != cube.layers.front().width)
            throw Error(found.string() + ": " + std::to_string(image.width) + " pixels wide, but px is " +
                        std::to_string(cube.layers.front().width));
        cube.layers.push_back(std::move(image));
    }
    return intoMapFrame(cube);
}

EnvironmentImages loadCubeCross(const std::filesystem::path& file) {
    const Image cross = readEnvironmentFile(file);
    if (cross.width % 4 != 0 || cross.height % 3 != 0 || cross.width / 4 != cross.height / 3)
        throw Error(file.string() + ": a horizontal cross is 4 x 3 square faces, got " +
                    std::to_string(cross.width) + "x" + std::to_string(cross.height));
    const int size = cross.width / 4;
    // Where each face (+x -x +y -y +z -z) sits in the cross, in face units.
    constexpr std::array<glm::ivec2, 6> kCells{{{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}}};
    EnvironmentImages cube{.kind = EnvironmentMapKind::Cube, .layers = {}};
    for (const glm::ivec2 cell : kCells) {
        Image face(size, size, 4, ColorSpace::Linear, Precision::F32);
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x)
                for (int c = 0; c < 4; ++c)
                    face.at(x, y, c) = cross.at(cell.x * size + x, cell.y * size + y, c);
        cube.layers.push_back(std::move(face));
    }
    return intoMapFrame(cube);
}

Radiance equirectangularRadiance(const std::filesystem::path& file) {
    auto image = std::make_shared<Image>(readEnvironmentFile(file));
    if (image->width < 2 || image->height < 2) throw Error(file.string() + ": too small for an environment");
    return [image](const glm::dvec3& mapDirection) {
        const glm::dvec3 d = glm::normalize(fileDirectionOfMap(mapDirection));
        // File convention: column = azimuth about +y, growing from -z through +x; row = the angle from +y.
        const double u = 0.5 + std::atan2(d.x, -d.z) / glm::two_pi<double>();
        const double v = std::acos(std::clamp(d.y, -1.0, 1.0)) / glm::pi<double>();
        SamplerDesc sampler = SamplerDesc::bilinear(Wrap::ClampToEdge);
        sampler.wrapU = Wrap::Repeat;
        const auto value = sampleReference(*image, sampler, u, v);
        return glm::dvec3(value[0], value[1], value[2]);
    };
}

EnvironmentImages convertEnvironment(const EnvironmentImages& map, EnvironmentMapKind kind, int size,
                                     int samples) {
    return makeEnvironmentImages(kind, size, radianceOf(map), samples);
}

} // namespace texgraph
