#include "texgraph/reference_quad.hpp"

#include "texgraph/combine_table.hpp"
#include "texgraph/mipmap.hpp"
#include "texgraph/reference_sampling.hpp"
#include "texgraph/reference_technique.hpp"
#include "texgraph/technique_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace texgraph {
namespace {

using Levels = std::vector<Image>;

class ReferenceEvaluator {
public:
    ReferenceEvaluator(const Technique& technique, const QuadView& quad, const ReferenceOptions& options)
        : technique_(technique), quad_(quad), options_(options) {}

    glm::dvec4 chain(const std::vector<Stage>& stages, PrimaryColor primary, int x, int y) {
        std::vector<glm::dvec4> values;
        for (const auto& stage : stages)
            values.push_back(textureValue(stage, x, y));
        const glm::dvec4 primaryColor = primaryAt(primary, x + 0.5, y + 0.5);
        return referenceCombineChain(stages, values, primaryColor, options_.quantizeBits);
    }

private:
    // The material under the light (shaders/include/technique_lighting.glsl), in double, at a point of the
    // quad: world position (X, Y, 0), normal +z, eye at (0, 0, 5).
    glm::dvec4 litAt(double px, double py) const {
        const auto surface = surfaceAt(px, py);
        const glm::dvec3 position(surface.objectPosition);
        const glm::dvec3 normal(0.0, 0.0, 1.0);
        const glm::dvec3 toEye = glm::normalize(glm::dvec3(0.0, 0.0, 5.0) - position);
        const glm::dvec3 toLight = glm::normalize(glm::dvec3(options_.light.towardsLight));
        const double lambert = std::max(glm::dot(normal, toLight), 0.0);
        const glm::dvec3 halfway = glm::normalize(toLight + toEye);
        const double highlight =
            lambert > 0.0 ? std::pow(std::max(glm::dot(normal, halfway), 0.0), technique_.material.shininess)
                          : 0.0;
        const glm::dvec3 light(options_.light.color);
        const glm::dvec3 diffuse = glm::dvec3(options_.light.ambient) + light * lambert;
        const glm::dvec3 color = glm::dvec3(technique_.material.diffuse) * diffuse +
                                 glm::dvec3(technique_.material.specular) * light * highlight;
        return glm::clamp(glm::dvec4(color, technique_.material.diffuse.a), 0.0, 1.0);
    }

    glm::dvec4 primaryAt(PrimaryColor primary, double px, double py) const {
        switch (primary) {
        case PrimaryColor::VertexColor:
            return glm::dvec4(1.0); // the generated quad's vertices are white
        case PrimaryColor::Material:
            return glm::dvec4(technique_.material.diffuse);
        case PrimaryColor::LightingPerPixel:
            return litAt(px, py);
        case PrimaryColor::LightingPerVertex: {
            // Gouraud: lit at the corners, interpolated over the two triangles like per-vertex texgen.
            return interpolateFromCorners([&](double x, double y) { return litAt(x, y); }, px, py);
        }
        }
        return glm::dvec4(1.0);
    }

    const Levels& levelsFor(const TextureSource& source) {
        const std::string key =
            source.path + "|" + std::to_string(static_cast<int>(source.procedural.kind)) + "|" +
            std::to_string(source.procedural.size) + "|" + std::to_string(source.procedural.cells) + "|" +
            std::to_string(source.procedural.seed) + "|" + std::to_string(source.procedural.colorA.r) +
            std::to_string(source.procedural.colorB.r) + std::to_string(static_cast<int>(source.colorSpace)) +
            std::to_string(source.mipmaps) + std::to_string(static_cast<int>(source.baseFormat));
        auto found = cache_.find(key);
        if (found != cache_.end()) return found->second;
        const Image image = loadTextureSourceImage(source, options_.baseDir);
        Levels levels = source.mipmaps ? generateMipChain(image) : Levels{image};
        // Vulkan decodes sRGB per texel before it filters (and substitutes the border colour after decoding):
        // decode every stored level once, then filter linear values. Alpha and intensity textures are stored
        // linear whatever the image says (texture.cpp does the same).
        const bool colorData =
            source.baseFormat != BaseFormat::Alpha && source.baseFormat != BaseFormat::Intensity;
        if (colorData && source.colorSpace == ColorSpace::Srgb)
            for (auto& level : levels) {
                for (int y = 0; y < level.height; ++y)
                    for (int x = 0; x < level.width; ++x)
                        for (int c = 0; c < std::min(level.channels, 3); ++c)
                            level.at(x, y, c) = static_cast<float>(referenceSrgbToLinear(level.at(x, y, c)));
                level.colorSpace = ColorSpace::Linear;
            }
        return cache_.emplace(key, std::move(levels)).first->second;
    }

    glm::dvec4 textureValue(const Stage& stage, int x, int y) {
        if (stage.texture.kind == TextureSource::Kind::Pass) {
            for (const auto& pass : technique_.passes)
                if (pass.name == stage.texture.pass) return chain(pass.stages, pass.primary, x, y);
            return glm::dvec4(0.0);
        }
        const auto& levels = levelsFor(stage.texture);
        const glm::dvec2 st = coordinate(stage, x + 0.5, y + 0.5);
        // The footprint of one pixel: differences to the neighbouring pixel centres, as the GPU takes them.
        const glm::dvec2 dx = coordinate(stage, x + 1.5, y + 0.5) - st;
        const glm::dvec2 dy = coordinate(stage, x + 0.5, y + 1.5) - st;
        const double lod = referenceLod(dx.x, dx.y, dy.x, dy.y, levels[0].width, levels[0].height);
        const auto linear = sampleReferenceMip(levels, stage.sampler, st.x, st.y, lod);
        const auto value = applyBaseFormat(stage.texture.baseFormat, linear);
        return {value[0], value[1], value[2], value[3]};
    }

    // The quad's surface at a point of the image (pixel units): the plane z = 0 from -1 to 1, seen by
    // Camera::orthographicOverSquare() (eye at z = 5, so eye space is the object moved by -5 along z).
    ReferenceVertex surfaceAt(double px, double py) const {
        const double size = static_cast<double>(quad_.size);
        const glm::dvec2 t{px / size, py / size};
        const glm::dvec2 position{-1.0 + 2.0 * t.x, 1.0 - 2.0 * t.y};
        ReferenceVertex vertex;
        vertex.objectPosition = glm::dvec4(position, 0.0, 1.0);
        vertex.eyePosition = glm::dvec4(position, -5.0, 1.0);
        vertex.eyeNormal = glm::dvec3(0.0, 0.0, 1.0);
        vertex.uv0 = glm::dvec2(quad_.uvMin) + t * (glm::dvec2(quad_.uvMax) - glm::dvec2(quad_.uvMin));
        vertex.uv1 = t;
        return vertex;
    }

    // A per-vertex quantity: `atPixel` evaluated at the quad's corners (in pixel units) and interpolated over
    // its two triangles (makePlane: corners 0 (-1,-1), 1 (1,-1), 2 (1,1), 3 (-1,1); triangles 0 1 2 and 0 2
    // 3), as the rasterizer interpolates a vertex output.
    template <typename AtPixel>
    glm::dvec4 interpolateFromCorners(const AtPixel& atPixel, double px, double py) const {
        const double size = static_cast<double>(quad_.size);
        auto corner = [&](double cx, double cy) { return atPixel(cx * size, (1.0 - cy) * size); };
        const glm::dvec4 v0 = corner(0, 0), v1 = corner(1, 0), v2 = corner(1, 1), v3 = corner(0, 1);
        const double cx = px / size, cy = 1.0 - py / size;
        if (cx >= cy) return v0 + cx * (v1 - v0) + cy * (v2 - v1);
        return v0 + cx * (v2 - v3) + cy * (v3 - v0);
    }

    glm::dvec2 coordinate(const Stage& stage, double px, double py) const {
        const auto& texCoord = stage.texCoord;
        const bool generated =
            texCoord.source != TexCoordSource::Uv0 && texCoord.source != TexCoordSource::Uv1;
        const glm::dvec4 c =
            generated && texCoord.evaluation == Evaluation::PerVertex
                ? interpolateFromCorners(
                      [&](double x, double y) { return referenceTexCoord(texCoord, surfaceAt(x, y)); }, px,
                      py)
                : referenceTexCoord(texCoord, surfaceAt(px, py));
        return applyTextureMatrix(stage.textureMatrix, c);
    }

    const Technique& technique_;
    const QuadView& quad_;
    const ReferenceOptions& options_;
    std::map<std::string, Levels> cache_;
};

// The technique's final blend over what the target holds (here the clear colour), with the same factor for
// colour and alpha, as the fused and present passes set it; the result lands in a float target unclamped.
double blendFactor(BlendFactor factor, const glm::dvec4& src, const glm::dvec4& dst, int channel) {
    const double srcAlpha = src.a, dstAlpha = dst.a;
    switch (factor) {
    case BlendFactor::Zero:
        return 0.0;
    case BlendFactor::One:
        return 1.0;
    case BlendFactor::SrcColor:
        return src[channel];
    case BlendFactor::OneMinusSrcColor:
        return 1.0 - src[channel];
    case BlendFactor::DstColor:
        return dst[channel];
    case BlendFactor::OneMinusDstColor:
        return 1.0 - dst[channel];
    case BlendFactor::SrcAlpha:
        return srcAlpha;
    case BlendFactor::OneMinusSrcAlpha:
        return 1.0 - srcAlpha;
    case BlendFactor::DstAlpha:
        return dstAlpha;
    case BlendFactor::OneMinusDstAlpha:
        return 1.0 - dstAlpha;
    case BlendFactor::ConstantColor:
    case BlendFactor::OneMinusConstantColor:
        return 0.0; // techniques have no blend constant of their own
    }
    return 1.0;
}

glm::dvec4 blendOver(const Blending& blending, const glm::dvec4& src, const glm::dvec4& dst) {
    glm::dvec4 result;
    for (int c = 0; c < 4; ++c)
        result[c] = src[c] * blendFactor(blending.source, src, dst, c) +
                    dst[c] * blendFactor(blending.destination, src, dst, c);
    return result;
}

} // namespace

glm::dvec2 quadPixelUv(const QuadView& quad, int x, int y) {
    const glm::dvec2 t{(x + 0.5) / quad.size, (y + 0.5) / quad.size};
    return glm::dvec2(quad.uvMin) + t * (glm::dvec2(quad.uvMax) - glm::dvec2(quad.uvMin));
}

Image referenceTechniqueQuad(const Technique& technique, const QuadView& quad,
                             const ReferenceOptions& options) {
    ReferenceEvaluator evaluator(technique, quad, options);
    const int size = static_cast<int>(quad.size);
    Image image(size, size, 4, ColorSpace::Linear, Precision::F32);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            glm::dvec4 color = evaluator.chain(technique.stages, technique.primary, x, y);
            if (!referenceAlphaTest(technique.alphaTest, color.a))
                color = options.clearColor;
            else if (technique.blending.enable)
                color = blendOver(technique.blending, color, options.clearColor);
            for (int c = 0; c < 4; ++c)
                image.at(x, y, c) = static_cast<float>(color[c]);
        }
    return image;
}

} // namespace texgraph
