#include "bump_check.hpp"

#include "technique_check.hpp"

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

MeshView bumpView(const SurfaceShape& shape, std::uint32_t size) {
    if (shape.kind == AnalyticSurface::Plane)
        return {.camera = Camera::orthographicOverSquare(), .width = size, .height = size};
    return {.camera = Camera{.eye = {0.0f, -4.2f, 2.2f}, .target = {0.0f, 0.0f, 0.0f}},
            .width = size,
            .height = size};
}

} // namespace texgraph::testing
