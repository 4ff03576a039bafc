#include "gl_unit_state.hpp"

#include "texgraph/error.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/mipmap.hpp"

#include <GL/osmesa.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <glm/gtc/type_ptr.hpp>
#include <vector>

namespace texgraph::testing::gl {
namespace {

constexpr int kOne = -1; // a stored channel that is the constant 1 (an image without alpha used with alpha)

struct TexelLayout {
    GLint internalFormat;
    GLenum format;
    std::vector<int> channels; // which image channel feeds each GL component
};

// The same choice of image channels as the engine's upload (the layout of each base format), into GL's
// internal format of that name. Alpha and intensity are never sRGB-decoded, as in the engine.
TexelLayout layoutFor(const Image& image, BaseFormat base) {
    const int alpha = image.channels == 2 || image.channels == 4 ? image.channels - 1 : -1;
    const int alphaOrOne = alpha >= 0 ? alpha : kOne;
    const int green = image.channels >= 3 ? 1 : 0, blue = image.channels >= 3 ? 2 : 0;
    const bool srgb = image.colorSpace == ColorSpace::Srgb;
    switch (base) {
    case BaseFormat::Alpha:
        return {GL_ALPHA8, GL_ALPHA, {alpha >= 0 ? alpha : 0}};
    case BaseFormat::Luminance:
        return {srgb ? GL_SLUMINANCE8 : GL_LUMINANCE8, GL_LUMINANCE, {0}};
    case BaseFormat::LuminanceAlpha:
        return {srgb ? GL_SLUMINANCE8_ALPHA8 : GL_LUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, {0, alphaOrOne}};
    case BaseFormat::Intensity:
        // INTENSITY has no pixel format of its own: LUMINANCE data becomes I = L.
        return {GL_INTENSITY8, GL_LUMINANCE, {0}};
    case BaseFormat::Rgb:
        return {srgb ? GL_SRGB8 : GL_RGB8, GL_RGB, {0, green, blue}};
    case BaseFormat::Rgba:
        return {srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, GL_RGBA, {0, green, blue, alphaOrOne}};
    }
    throw Error("OpenGL oracle: unknown base format");
}

std::vector<std::uint8_t> texelBytes(const Image& level, const std::vector<int>& channels) {
    std::vector<std::uint8_t> bytes;
    bytes.reserve(static_cast<std::size_t>(level.width) * static_cast<std::size_t>(level.height) *
                  channels.size());
    for (int y = 0; y < level.height; ++y)
        for (int x = 0; x < level.width; ++x)
            for (int channel : channels) {
                const float value = channel == kOne ? 1.0f : level.at(x, y, channel);
                bytes.push_back(
                    static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f)));
            }
    return bytes;
}

GLint wrapMode(Wrap wrap) {
    switch (wrap) {
    case Wrap::Repeat:
        return GL_REPEAT;
    case Wrap::MirroredRepeat:
        return GL_MIRRORED_REPEAT;
    case Wrap::ClampToEdge:
        return GL_CLAMP_TO_EDGE;
    case Wrap::ClampToBorder:
        return GL_CLAMP_TO_BORDER;
    }
    return GL_REPEAT;
}

GLint minFilter(const SamplerDesc& sampler) {
    const bool linear = sampler.minFilter == Filter::Linear;
    switch (sampler.mipMode) {
    case MipMode::None:
        return linear ? GL_LINEAR : GL_NEAREST;
    case MipMode::Nearest:
        return linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    case MipMode::Linear:
        return linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
    }
    return GL_LINEAR;
}

void applySampler(const SamplerDesc& sampler, int levelCount) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                    sampler.magFilter == Filter::Linear ? GL_LINEAR : GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minFilter(sampler));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrapMode(sampler.wrapU));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrapMode(sampler.wrapV));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, wrapMode(sampler.wrapW));
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, sampler.borderColor.data());
    // A texture without mips is complete with a mip filter only when its level range ends at level 0, as a
    // Vulkan sampler with a mip mode simply reads the one level there is.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levelCount - 1);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, sampler.minLod);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, sampler.maxLod);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, sampler.lodBias);
}

GLint combineFunction(CombineFunction function) {
    switch (function) {
    case CombineFunction::Replace:
        return GL_REPLACE;
    case CombineFunction::Modulate:
        return GL_MODULATE;
    case CombineFunction::Add:
        return GL_ADD;
    case CombineFunction::AddSigned:
        return GL_ADD_SIGNED;
    case CombineFunction::Interpolate:
        return GL_INTERPOLATE;
    case CombineFunction::Subtract:
        return GL_SUBTRACT;
    case CombineFunction::Dot3Rgb:
        return GL_DOT3_RGB;
    case CombineFunction::Dot3Rgba:
        return GL_DOT3_RGBA;
    case CombineFunction::MetallicRoughness: // no fixed-function form: the oracle never draws it
        throw Error("the GL oracle has no form of METALLIC_ROUGHNESS");
    }
    return GL_MODULATE;
}

GLint combineSource(const CombineSource& source) {
    switch (source.kind) {
    case SourceKind::Texture:
        return GL_TEXTURE;
    case SourceKind::TextureUnit:
        return GL_TEXTURE0 + source.unit; // the crossbar (GL 1.4): stage n is texture unit n
    case SourceKind::Constant:
        return GL_CONSTANT;
    case SourceKind::PrimaryColor:
        return GL_PRIMARY_COLOR;
    case SourceKind::Previous:
        return GL_PREVIOUS;
    }
    return GL_PREVIOUS;
}

GLint combineOperand(Operand operand) {
    switch (operand) {
    case Operand::SrcColor:
        return GL_SRC_COLOR;
    case Operand::OneMinusSrcColor:
        return GL_ONE_MINUS_SRC_COLOR;
    case Operand::SrcAlpha:
        return GL_SRC_ALPHA;
    case Operand::OneMinusSrcAlpha:
        return GL_ONE_MINUS_SRC_ALPHA;
    }
    return GL_SRC_COLOR;
}

void applyCombine(const Combine& combine) {
    constexpr std::array<GLenum, 3> rgbSources{GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB};
    constexpr std::array<GLenum, 3> alphaSources{GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA};
    constexpr std::array<GLenum, 3> rgbOperands{GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB};
    constexpr std::array<GLenum, 3> alphaOperands{GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA};
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, combineFunction(combine.rgb.function));
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, combineFunction(combine.alpha.function));
    for (std::size_t i = 0; i < 3; ++i) {
        glTexEnvi(GL_TEXTURE_ENV, rgbSources[i], combineSource(combine.rgb.sources[i]));
        glTexEnvi(GL_TEXTURE_ENV, alphaSources[i], combineSource(combine.alpha.sources[i]));
        glTexEnvi(GL_TEXTURE_ENV, rgbOperands[i], combineOperand(combine.rgb.operands[i]));
        glTexEnvi(GL_TEXTURE_ENV, alphaOperands[i], combineOperand(combine.alpha.operands[i]));
    }
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, static_cast<float>(combine.rgb.scale));
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, static_cast<float>(combine.alpha.scale));
}

GLint envMode(EnvMode mode) {
    switch (mode) {
    case EnvMode::Replace:
        return GL_REPLACE;
    case EnvMode::Modulate:
        return GL_MODULATE;
    case EnvMode::Decal:
        return GL_DECAL;
    case EnvMode::Blend:
        return GL_BLEND;
    case EnvMode::Add:
        return GL_ADD;
    case EnvMode::Combine:
        return GL_COMBINE;
    }
    return GL_MODULATE;
}

constexpr std::array<GLenum, 4> kCoordinates{GL_S, GL_T, GL_R, GL_Q};
constexpr std::array<GLenum, 4> kCoordinateEnables{GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                                   GL_TEXTURE_GEN_Q};

// OBJECT_LINEAR or EYE_LINEAR on s, t, r, and on q only with a non-zero q plane: texgraph's zero q plane
// means q = 1, which is the q that an ungenerated coordinate keeps (the vertex's texture coordinate).
void linearTexgen(GLint mode, GLenum planeName, const TexCoordDesc& texCoord) {
    for (std::size_t i = 0; i < 4; ++i) {
        if (i == 3 && texCoord.planes[3] == glm::vec4(0.0f)) continue;
        glTexGeni(kCoordinates[i], GL_TEXTURE_GEN_MODE, mode);
        glTexGenfv(kCoordinates[i], planeName, glm::value_ptr(texCoord.planes[i]));
        glEnable(kCoordinateEnables[i]);
    }
}

void directionTexgen(GLint mode, int coordinates) {
    for (int i = 0; i < coordinates; ++i) {
        glTexGeni(kCoordinates[static_cast<std::size_t>(i)], GL_TEXTURE_GEN_MODE, mode);
        glEnable(kCoordinateEnables[static_cast<std::size_t>(i)]);
    }
}

} // namespace

unsigned int uploadStageTexture(const Stage& stage, const std::filesystem::path& baseDir) {
    const TextureSource& source = stage.texture;
    Image image = loadTextureSourceImage(source, baseDir);
    if (image.precision != Precision::U8)
        throw Error("OpenGL oracle: only 8-bit texture images are uploaded (the engine stores others as "
                    "float formats, which GL 1.x fixed function does not have)");
    if (source.baseFormat == BaseFormat::Alpha || source.baseFormat == BaseFormat::Intensity)
        image.colorSpace = ColorSpace::Linear;
    const std::vector<Image> levels =
        source.mipmaps ? generateMipChain(image, source.mipOptions) : std::vector<Image>{image};
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (std::size_t level = 0; level < levels.size(); ++level) {
        const TexelLayout layout = layoutFor(levels[level], source.baseFormat);
        const std::vector<std::uint8_t> bytes = texelBytes(levels[level], layout.channels);
        glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(level), layout.internalFormat, levels[level].width,
                     levels[level].height, 0, layout.format, GL_UNSIGNED_BYTE, bytes.data());
    }
    applySampler(stage.sampler, static_cast<int>(levels.size()));
    return name;
}

void applyTextureEnvironment(const Stage& stage) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, envMode(stage.mode));
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, glm::value_ptr(stage.constant));
    if (stage.mode == EnvMode::Combine) applyCombine(stage.combine);
}

// glTexGen set for each coordinate on its own, as texgraph's `perCoordinate` says; an OFF coordinate keeps
// the vertex's (u, v, 0, 1).
void perCoordinateTexgen(const TexCoordDesc& texCoord) {
    for (std::size_t i = 0; i < 4; ++i) {
        const TexGenMode mode = texCoord.perCoordinate[i];
        if (mode == TexGenMode::Off) continue;
        const bool linear = mode == TexGenMode::ObjectLinear || mode == TexGenMode::EyeLinear;
        if (linear && i == 3 && texCoord.planes[3] == glm::vec4(0.0f)) continue; // texgraph: q = 1
        if (mode == TexGenMode::EyeLinear) {
            glMatrixMode(GL_MODELVIEW);
            glLoadMatrixf(glm::value_ptr(texCoord.eyePlaneModelView));
        }
        const GLint glMode = mode == TexGenMode::ObjectLinear    ? GL_OBJECT_LINEAR
                             : mode == TexGenMode::EyeLinear     ? GL_EYE_LINEAR
                             : mode == TexGenMode::SphereMap     ? GL_SPHERE_MAP
                             : mode == TexGenMode::ReflectionMap ? GL_REFLECTION_MAP
                                                                 : GL_NORMAL_MAP;
        glTexGeni(kCoordinates[i], GL_TEXTURE_GEN_MODE, glMode);
        if (linear)
            glTexGenfv(kCoordinates[i], mode == TexGenMode::ObjectLinear ? GL_OBJECT_PLANE : GL_EYE_PLANE,
                       glm::value_ptr(texCoord.planes[i]));
        glEnable(kCoordinateEnables[i]);
    }
}

void applyTexgen(const TexCoordDesc& texCoord) {
    for (GLenum enable : kCoordinateEnables)
        glDisable(enable);
    if (generatesCoordinates(texCoord) && uvSetOf(texCoord.source) >= 0) {
        perCoordinateTexgen(texCoord);
        return;
    }
    switch (texCoord.source) {
    case TexCoordSource::ObjectLinear:
        linearTexgen(GL_OBJECT_LINEAR, GL_OBJECT_PLANE, texCoord);
        break;
    case TexCoordSource::EyeLinear:
        // GL keeps p * M^-1 for the modelview M in effect when the plane is given: texgraph's rule.
        glMatrixMode(GL_MODELVIEW);
        glLoadMatrixf(glm::value_ptr(texCoord.eyePlaneModelView));
        linearTexgen(GL_EYE_LINEAR, GL_EYE_PLANE, texCoord);
        break;
    case TexCoordSource::SphereMap:
        directionTexgen(GL_SPHERE_MAP, 2);
        break;
    case TexCoordSource::ReflectionMap:
        directionTexgen(GL_REFLECTION_MAP, 3);
        break;
    case TexCoordSource::NormalMap:
        directionTexgen(GL_NORMAL_MAP, 3);
        break;
    default:
        break; // UV0 .. UV3: the vertex's coordinate (glRefusal turned the others away)
    }
}

} // namespace texgraph::testing::gl
