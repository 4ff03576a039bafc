#include "bump_check.hpp"

#include "technique_check.hpp"
#include "texgraph/bump.hpp"
#include "texgraph/image_io.hpp"

#include <filesystem>
#include <limits>

namespace texgraph::testing {

Technique normalsTechnique() {
    return Technique{
        .name = "normals", .stages = {primaryColorStage()}, .primary = PrimaryColor::SurfaceNormal};
}

Technique bumpedNormals(BumpVariant variant, BumpStorage storage, float scale, float uvLength) {
    Technique technique = normalsTechnique();
    technique.bump = {
        .variant = variant,
        .height = {.kind = TextureSource::Kind::Procedural,
                   .procedural = {.kind = ProceduralKind::SineBumps, .size = 256, .cells = kBumpCells}},
        .sampler = SamplerDesc::bilinear(Wrap::Repeat),
        .scale = scale,
        .storage = storage,
        .normalMapUvLength = uvLength};
    technique.bump.height.mipmaps = false;
    return technique;
}

TextureSource heightWithNaNRow(const std::string& folder, int cells) {
    Image height = makeSineBumps(64, cells);
    for (int x = 0; x < 64; ++x)
        height.at(x, 20, 0) = std::numeric_limits<float>::quiet_NaN();
    const auto dir = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / folder;
    std::filesystem::create_directories(dir);
    const auto file = dir / "nan-height.exr";
    writeImage(file.string(), height);
    return {.kind = TextureSource::Kind::File,
            .path = file.string(),
            .colorSpace = ColorSpace::Linear,
            .mipmaps = false};
}

MeshView bumpView(const SurfaceShape& shape, std::uint32_t size) {
    if (shape.kind == AnalyticSurface::Plane)
        return {.camera = Camera::orthographicOverSquare(), .width = size, .height = size};
    return {.camera = Camera{.eye = {0.0f, -4.2f, 2.2f}, .target = {0.0f, 0.0f, 0.0f}},
            .width = size,
            .height = size};
}

} // namespace texgraph::testing
