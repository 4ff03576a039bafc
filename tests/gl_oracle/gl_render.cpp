// The oracle's drawing: an OSMesa compatibility context over a client RGBA8 buffer, the technique's state
// unit by unit, the lighting set so that GL computes the engine's formula, and the mesh in immediate mode.
#define GL_GLEXT_PROTOTYPES // glBlendFuncSeparate (GL 1.4), which OSMesa exports
#include "gl_oracle.hpp"
#include "gl_unit_state.hpp"
#include "texgraph/error.hpp"
#include "texgraph/technique_names.hpp"

#include <GL/osmesa.h>
#include <chrono>
#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <vector>

namespace texgraph::testing {
namespace {

// One OSMesa context made current over its own buffer for the lifetime of the object.
class OsMesaTarget {
public:
    OsMesaTarget(std::uint32_t width, std::uint32_t height)
        : buffer_(static_cast<std::size_t>(width) * height * 4), width_(width), height_(height) {
        context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
        if (context_ == nullptr) throw Error("OpenGL oracle: OSMesaCreateContextExt failed");
        if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, static_cast<GLsizei>(width),
                               static_cast<GLsizei>(height))) {
            OSMesaDestroyContext(context_);
            throw Error("OpenGL oracle: OSMesaMakeCurrent failed");
        }
    }
    ~OsMesaTarget() { OSMesaDestroyContext(context_); }
    OsMesaTarget(const OsMesaTarget&) = delete;
    OsMesaTarget& operator=(const OsMesaTarget&) = delete;

    // The framebuffer's bytes, top row first (GL's rows run bottom-up; the engine's images are upright).
    std::vector<std::uint8_t> readTopRowFirst() const {
        std::vector<std::uint8_t> bottomUp(buffer_.size()), topDown(buffer_.size());
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, static_cast<GLsizei>(width_), static_cast<GLsizei>(height_), GL_RGBA,
                     GL_UNSIGNED_BYTE, bottomUp.data());
        const std::size_t row = static_cast<std::size_t>(width_) * 4;
        for (std::size_t y = 0; y < height_; ++y)
            std::copy_n(bottomUp.begin() + static_cast<std::ptrdiff_t>((height_ - 1 - y) * row), row,
                        topDown.begin() + static_cast<std::ptrdiff_t>(y * row));
        return topDown;
    }

private:
    OSMesaContext context_ = nullptr;
    std::vector<std::uint8_t> buffer_;
    std::uint32_t width_, height_;
};

void checkGlErrors(const char* when) {
    if (const GLenum error = glGetError(); error != GL_NO_ERROR)
        throw Error(std::string("OpenGL oracle: GL error 0x") + std::to_string(error) + " " + when);
}

GLenum compareFunction(CompareFunction function) {
    switch (function) {
    case CompareFunction::Never:
        return GL_NEVER;
    case CompareFunction::Less:
        return GL_LESS;
    case CompareFunction::Equal:
        return GL_EQUAL;
    case CompareFunction::LessOrEqual:
        return GL_LEQUAL;
    case CompareFunction::Greater:
        return GL_GREATER;
    case CompareFunction::NotEqual:
        return GL_NOTEQUAL;
    case CompareFunction::GreaterOrEqual:
        return GL_GEQUAL;
    case CompareFunction::Always:
        return GL_ALWAYS;
    }
    return GL_ALWAYS;
}

GLenum blendFactor(BlendFactor factor) {
    switch (factor) {
    case BlendFactor::Zero:
        return GL_ZERO;
    case BlendFactor::One:
        return GL_ONE;
    case BlendFactor::SrcColor:
        return GL_SRC_COLOR;
    case BlendFactor::OneMinusSrcColor:
        return GL_ONE_MINUS_SRC_COLOR;
    case BlendFactor::DstColor:
        return GL_DST_COLOR;
    case BlendFactor::OneMinusDstColor:
        return GL_ONE_MINUS_DST_COLOR;
    case BlendFactor::SrcAlpha:
        return GL_SRC_ALPHA;
    case BlendFactor::OneMinusSrcAlpha:
        return GL_ONE_MINUS_SRC_ALPHA;
    case BlendFactor::DstAlpha:
        return GL_DST_ALPHA;
    case BlendFactor::OneMinusDstAlpha:
        return GL_ONE_MINUS_DST_ALPHA;
    case BlendFactor::ConstantColor:
        return GL_CONSTANT_COLOR;
    case BlendFactor::OneMinusConstantColor:
        return GL_ONE_MINUS_CONSTANT_COLOR;
    }
    return GL_ONE;
}

// The engine's projection maps depth to [0, 1]; GL's clip space wants [-1, 1]: z' = 2z - w.
glm::mat4 glProjection(const Camera& camera, float aspect) {
    glm::mat4 depthToGl(1.0f);
    depthToGl[2][2] = 2.0f;
    depthToGl[3][2] = -1.0f;
    return depthToGl * camera.projection(aspect);
}

// GL lighting set to compute reference_lighting's formula, per vertex: the engine's ambient term is the
// diffuse colour times light.ambient (so the scene ambient is light.ambient, the light's own ambient 0 and
// the material ambient its diffuse), the viewer is local, and the light (the technique's own, or the
// scene's) is positioned in world space under the view matrix. The diffuse-only and specular-only colours
// zero the other term; the specular term alone has alpha 1, which GL takes from the material's diffuse
// alpha. COLOR_MATERIAL (AMBIENT_AND_DIFFUSE) takes both from glColor, as the engine takes them from the
// vertex colour; two-sided lighting is GL_LIGHT_MODEL_TWO_SIDE.
void applyLighting(const Technique& technique, PrimaryColor primary, const GlScene& scene) {
    const PrimaryColorInfo terms = primaryColorInfo(primary);
    const bool diffuse = terms.diffuseWeight > 0.0, specular = terms.specularWeight > 0.0;
    const Light light = techniqueLight(technique, scene.light);
    const glm::vec4 black(0.0f, 0.0f, 0.0f, 1.0f);
    const glm::vec4 materialDiffuse =
        diffuse ? technique.material.diffuse : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    const glm::vec4 materialSpecular = specular ? glm::vec4(technique.material.specular, 1.0f) : black;
    const glm::vec4 sceneAmbient = diffuse ? glm::vec4(light.ambient, 1.0f) : black;
    const glm::vec4 position = light.position.w == 0.0f
                                   ? glm::vec4(glm::normalize(glm::vec3(light.position)), 0.0f)
                                   : glm::vec4(glm::vec3(light.position), 1.0f);

    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(scene.camera.view()));
    glLightfv(GL_LIGHT0, GL_POSITION, glm::value_ptr(position));
    glLightfv(GL_LIGHT0, GL_AMBIENT, glm::value_ptr(black));
    glLightfv(GL_LIGHT0, GL_DIFFUSE, glm::value_ptr(glm::vec4(light.diffuse, 1.0f)));
    glLightfv(GL_LIGHT0, GL_SPECULAR, glm::value_ptr(glm::vec4(light.specular, 1.0f)));
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(sceneAmbient));
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, technique.lightModel.twoSide ? GL_TRUE : GL_FALSE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, glm::value_ptr(materialDiffuse));
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, glm::value_ptr(materialDiffuse));
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, glm::value_ptr(materialSpecular));
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, glm::value_ptr(glm::vec4(0.0f)));
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, technique.material.shininess);
    if (technique.material.colorMaterial) {
        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
    } else {
        glDisable(GL_COLOR_MATERIAL);
    }
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
}

// The alpha test and blending of one drawn chain: the technique's for its own, a FRAMEBUFFER pass's own.
void applyFragmentOperations(const AlphaTest& alphaTest, const Blending& blending) {
    if (alphaTest.function != CompareFunction::Always) {
        glEnable(GL_ALPHA_TEST);
        glAlphaFunc(compareFunction(alphaTest.function), alphaTest.reference);
    } else {
        glDisable(GL_ALPHA_TEST);
    }
    if (blending.enable) {
        glEnable(GL_BLEND);
        glBlendFunc(blendFactor(blending.source), blendFactor(blending.destination));
        const glm::vec4& c = blending.constant;
        glBlendColor(c.r, c.g, c.b, c.a);
    } else {
        glDisable(GL_BLEND);
    }
}

void applyDepth(const DepthTest& depth) {
    if (depth.test) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(compareFunction(depth.function));
    } else {
        glDisable(GL_DEPTH_TEST);
    }
    glDepthMask(depth.write ? GL_TRUE : GL_FALSE);
}

// The draw's geometry state: counter-clockwise front faces, culled as the technique says (glCullFace).
void applyGeometryState(const Technique& technique, const GlScene& scene) {
    glViewport(0, 0, static_cast<GLsizei>(scene.width), static_cast<GLsizei>(scene.height));
    glMatrixMode(GL_PROJECTION);
    const float aspect = static_cast<float>(scene.width) / static_cast<float>(scene.height);
    glLoadMatrixf(glm::value_ptr(glProjection(scene.camera, aspect)));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(scene.camera.view() * scene.model));
    glEnable(GL_NORMALIZE); // texgen and lighting use the unit eye-space normal, as the engine does
    glFrontFace(GL_CCW);
    if (technique.cull == CullMode::None) {
        glDisable(GL_CULL_FACE);
    } else {
        glCullFace(technique.cull == CullMode::Back ? GL_BACK : GL_FRONT);
        glEnable(GL_CULL_FACE);
    }
}

// Immediate mode, vertex by vertex: each unit gets the coordinate its stage reads (texgen units (0,0,0,1),
// so that what GL does not generate is texgraph's r = 0, q = 1).
void drawMesh(const std::vector<Stage>& stages, const MeshData& mesh, bool textured, bool vertexColor,
              const glm::vec4& flatColor) {
    glBegin(GL_TRIANGLES);
    for (const std::uint32_t index : mesh.indices) {
        const Vertex& v = mesh.vertices.at(index);
        if (textured)
            for (std::size_t unit = 0; unit < stages.size(); ++unit) {
                const GLenum target = GL_TEXTURE0 + static_cast<GLenum>(unit);
                const int set = uvSetOf(stages[unit].texCoord.source);
                if (set >= 0)
                    glMultiTexCoord4f(target, uvSet(v, set).x, uvSet(v, set).y, 0.0f, 1.0f);
                else
                    glMultiTexCoord4f(target, 0.0f, 0.0f, 0.0f, 1.0f);
            }
        glColor4fv(glm::value_ptr(vertexColor ? v.color : flatColor));
        glNormal3fv(glm::value_ptr(v.normal));
        glVertex3fv(glm::value_ptr(v.position));
    }
    glEnd();
}

// The texture units any chain may use (Mesa's fixed-function GL_MAX_TEXTURE_UNITS).
constexpr std::size_t kUnitsInUse = 8;

Image imageFromBytes(const std::vector<std::uint8_t>& bytes, std::uint32_t width, std::uint32_t height) {
    Image image(static_cast<int>(width), static_cast<int>(height), 4, ColorSpace::Linear, Precision::U8);
    for (std::size_t i = 0; i < bytes.size(); ++i)
        image.pixels[i] = static_cast<float>(bytes[i]) / 255.0f;
    return image;
}

// Every chain's textures, uploaded once: the main chain's, then each FRAMEBUFFER pass's, unit by unit.
std::vector<std::vector<GLuint>> uploadTextures(const Technique& technique, const GlScene& scene) {
    std::vector<std::vector<GLuint>> chains;
    auto upload = [&](const std::vector<Stage>& stages) {
        std::vector<GLuint>& names = chains.emplace_back();
        for (std::size_t unit = 0; unit < stages.size(); ++unit) {
            glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
            names.push_back(gl::uploadStageTexture(stages[unit], scene.baseDir));
        }
    };
    upload(technique.stages);
    for (const ExtraPass& pass : technique.passes)
        upload(pass.stages);
    checkGlErrors("uploading the textures");
    return chains;
}

// One chain drawn as GL draws one pass: its stages on units 0.., the others off, its primary colour.
void drawChain(const Technique& technique, const std::vector<Stage>& stages, PrimaryColor primary,
               const GlScene& scene, const std::vector<GLuint>& textures) {
    for (std::size_t unit = 0; unit < kUnitsInUse; ++unit) {
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
        glDisable(GL_TEXTURE_2D);
    }
    for (std::size_t unit = 0; unit < stages.size(); ++unit) {
        const Stage& stage = stages[unit];
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
        glBindTexture(GL_TEXTURE_2D, textures[unit]);
        glEnable(GL_TEXTURE_2D);
        gl::applyTextureEnvironment(stage);
        gl::applyTexgen(stage.texCoord);
        glMatrixMode(GL_TEXTURE);
        glLoadMatrixf(glm::value_ptr(stage.textureMatrix));
    }
    checkGlErrors("setting the texture units");
    if (primaryColorInfo(primary).lit)
        applyLighting(technique, primary, scene);
    else
        glDisable(GL_LIGHTING);
    applyGeometryState(technique, scene);
    checkGlErrors("setting the draw state");
    const bool vertexColor = primary == PrimaryColor::VertexColor ||
                             (primaryColorInfo(primary).lit && technique.material.colorMaterial);
    drawMesh(stages, *scene.mesh, true, vertexColor, technique.material.diffuse);
}

// The main chain one stage per pass on unit 0 (GlForm::MultiPass), each later stage blended by the factors
// its env mode has in the framebuffer. Returns the passes drawn.
std::size_t drawChainPerStage(const Technique& technique, const GlScene& scene, const std::vector<GLuint>& textures) {
    for (std::size_t i = 0; i < technique.stages.size(); ++i) {
        Stage stage = technique.stages[i];
        if (i > 0) {
            // Colour and alpha factors apart (glBlendFuncSeparate): GL's ADD multiplies alpha, DECAL keeps it.
            struct Factors {
                bool blend;
                GLenum color, colorDestination, alpha, alphaDestination;
            };
            Factors factors{};
            switch (stage.mode) {
            case EnvMode::Replace:
                factors = {false, GL_ONE, GL_ZERO, GL_ONE, GL_ZERO};
                break;
            case EnvMode::Modulate:
                factors = {true, GL_DST_COLOR, GL_ZERO, GL_DST_ALPHA, GL_ZERO};
                break;
            case EnvMode::Add:
                factors = {true, GL_ONE, GL_ONE, GL_DST_ALPHA, GL_ZERO};
                break;
            case EnvMode::Decal:
                factors = {true, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE};
                break;
            default:
                throw Error("OpenGL oracle: stage " + std::to_string(i) + " (" + std::string(envModeName(stage.mode)) +
                            ") has no blend-function form for GL's multi-pass form");
            }
            stage.mode = EnvMode::Replace; // the texel is the pass's colour; the blend does the combining
            if (factors.blend) {
                glEnable(GL_BLEND);
                glBlendFuncSeparate(factors.color, factors.colorDestination, factors.alpha, factors.alphaDestination);
            } else {
                glDisable(GL_BLEND);
            }
            applyDepth({.test = true, .write = false, .function = CompareFunction::Equal});
        }
        drawChain(technique, {stage}, technique.primary, scene, {textures[i]});
    }
    return technique.stages.size();
}

// One frame: cleared, the technique's chain, then GL's multi-pass rendering (each FRAMEBUFFER pass over the
// same geometry, depth EQUAL without writes, with its own alpha test and blending), finished.
std::size_t drawFrame(const Technique& technique, const GlScene& scene,
                      const std::vector<std::vector<GLuint>>& textures, GlForm form = GlForm::MultiTexture) {
    glClearColor(scene.clearColor.r, scene.clearColor.g, scene.clearColor.b, scene.clearColor.a);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    applyFragmentOperations(technique.alphaTest, technique.blending);
    applyDepth(technique.depth);
    std::size_t passes = 1;
    if (form == GlForm::MultiPass)
        passes = drawChainPerStage(technique, scene, textures[0]);
    else
        drawChain(technique, technique.stages, technique.primary, scene, textures[0]);
    for (std::size_t i = 0; i < technique.passes.size(); ++i) {
        const ExtraPass& pass = technique.passes[i];
        applyFragmentOperations(pass.alphaTest, pass.blending);
        applyDepth({.test = true, .write = false, .function = CompareFunction::Equal});
        drawChain(technique, pass.stages, pass.primary, scene, textures[i + 1]);
        ++passes;
    }
    glFinish();
    checkGlErrors("drawing");
    return passes;
}

void deleteTextures(const std::vector<std::vector<GLuint>>& textures) {
    for (const auto& names : textures)
        glDeleteTextures(static_cast<GLsizei>(names.size()), names.data());
}

void checkDrawable(const Technique& technique, const GlScene& scene) {
    if (auto refusal = glRefusal(technique)) throw Error(*refusal);
    if (scene.mesh == nullptr) throw Error("OpenGL oracle: the scene has no mesh");
}

} // namespace

bool glOracleAvailable() {
    return true;
}

GlTimedRender timeWithGl(const Technique& technique, const GlScene& scene, int warmUpFrames, int frames,
                         GlForm form) {
    checkDrawable(technique, scene);
    OsMesaTarget target(scene.width, scene.height);
    const auto textures = uploadTextures(technique, scene);
    GlTimedRender timed;
    for (int frame = 0; frame < warmUpFrames + frames; ++frame) {
        const auto start = std::chrono::steady_clock::now();
        timed.passes = drawFrame(technique, scene, textures, form);
        const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
        if (frame >= warmUpFrames) timed.frameMs.push_back(elapsed.count());
    }
    timed.image = imageFromBytes(target.readTopRowFirst(), scene.width, scene.height);
    deleteTextures(textures);
    return timed;
}

GlRender renderWithGl(const Technique& technique, const GlScene& scene) {
    checkDrawable(technique, scene);
    OsMesaTarget target(scene.width, scene.height);
    const auto textures = uploadTextures(technique, scene);
    drawFrame(technique, scene, textures);
    GlRender render{.image = imageFromBytes(target.readTopRowFirst(), scene.width, scene.height),
                    .covered = {}};

    // Coverage: the same triangles, culling and depth test, drawn flat white over black.
    for (std::size_t unit = 0; unit < kUnitsInUse; ++unit) {
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
        glDisable(GL_TEXTURE_2D);
    }
    glDisable(GL_LIGHTING);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_BLEND);
    applyDepth(technique.depth);
    glDepthMask(GL_TRUE);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    applyGeometryState(technique, scene);
    drawMesh({}, *scene.mesh, false, false, glm::vec4(1.0f));
    glFinish();
    const std::vector<std::uint8_t> coverage = target.readTopRowFirst();
    render.covered.resize(coverage.size() / 4);
    for (std::size_t pixel = 0; pixel < render.covered.size(); ++pixel)
        render.covered[pixel] = coverage[pixel * 4] > 127 ? 1 : 0;
    deleteTextures(textures);
    checkGlErrors("reading back");
    return render;
}

} // namespace texgraph::testing
