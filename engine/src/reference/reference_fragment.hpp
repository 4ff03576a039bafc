// The colour a technique's generated shaders compute at one fragment of a mesh, in double precision: the
// vertex shader's outputs at the triangle's vertices, interpolated with the fragment's perspective-correct
// weights exactly where the generated shaders interpolate (per-vertex texgen and Gouraud lighting are
// evaluated at the vertices and their results interpolated; per-pixel ones evaluate the interpolated
// position and normal), texture values at the level of detail of the differences to the neighbouring pixel
// centres, and the combine chain with the extra passes it reads evaluated at the same fragment.
#pragma once

#include "reference/reference_technique.hpp"
#include "reference/reference_texture_levels.hpp"
#include "texgraph/mesh.hpp"
#include "texgraph/plan.hpp"
#include "texgraph/reference_mesh.hpp"

#include <array>
#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <optional>

namespace texgraph {

// What the generated vertex shader outputs for one vertex (shader_generator.cpp's varyings), in double. The
// normals are as the shader computes them, not normalized: the shader interpolates them so, and every
// function that reads one normalizes it first.
struct ShadedVertex {
    ReferenceVertex surface; // object and eye position, eye normal (not unit length here), uv0, uv1
    glm::dvec3 worldPosition{0.0};
    glm::dvec3 worldNormal{0.0, 0.0, 1.0};
    glm::dvec4 color{1.0};
};

// world = model p; world normal = inverse-transpose(mat3(model)) n; eye = view world; eye normal =
// mat3(view) world normal.
ShadedVertex shadeVertex(const Vertex& vertex, const glm::dmat4& model, const glm::dmat4& view);

// Where a fragment lies: its triangle's vertices and their weights at the pixel centre and at the centres
// of the pixels to its right and below (on the same triangle's plane).
struct FragmentSite {
    std::array<const ShadedVertex*, 3> vertices{};
    glm::dvec3 centre{0.0};
    glm::dvec3 right{0.0};
    glm::dvec3 below{0.0};
    bool frontFacing = true; // two-sided lighting turns a back face's normal around
};

struct FragmentShading {
    std::optional<int> quantizeBits; // every stage stored in this many bits (referenceCombineChain)
    Light light;                     // techniqueLight(): the technique's, or the frame's
    glm::dvec3 eye{0.0};             // the camera's world position
    std::filesystem::path baseDir;   // for file textures
    // What cube-map passes are stored in: their texels are rounded to it (the plan's intermediate).
    IntermediatePrecision cubeStorage = IntermediatePrecision::Rgba32F;
    std::optional<ReferenceImageLighting> imageLighting; // what METALLIC_ROUGHNESS stages are lit by
};

class ReferenceFragmentShader {
public:
    // `technique` must outlive the shader.
    ReferenceFragmentShader(const Technique& technique, FragmentShading shading);

    // The technique's colour at the fragment before the alpha test and blending.
    glm::dvec4 shade(const FragmentSite& site);
    // An extra pass's chain at the fragment (a FRAMEBUFFER pass's colour before its alpha test and blend).
    glm::dvec4 shadePass(const ExtraPass& pass, const FragmentSite& site);

private:
    glm::dvec4 chain(const std::vector<Stage>& stages, PrimaryColor primary, const FragmentSite& site);
    glm::dvec4 primaryColor(PrimaryColor primary, const FragmentSite& site) const;
    glm::dvec3 shadingNormal(const FragmentSite& site) const;
    glm::dvec4 textureValue(const Stage& stage, const FragmentSite& site);
    glm::dvec4 sampledValue(const Stage& stage, const FragmentSite& site); // before the clamp
    glm::dvec4 coordinate(const Stage& stage, const FragmentSite& site, const glm::dvec3& weights) const;
    const std::array<Image, 6>& cubeFaces(const ExtraPass& pass);

    const Technique& technique_;
    FragmentShading shading_;
    ReferenceTextureLevels levels_;
    std::map<std::string, std::array<Image, 6>> cubes_; // cube-map passes, rendered on first use
    std::map<const TextureSource*, std::array<Image, 6>> environmentCubes_; // ENVIRONMENT cube maps
    std::vector<std::array<Image, 6>> prefilteredLevels_; // the image lighting's cube, a face array per level
    const std::array<Image, 6>& environmentCube(const TextureSource& source);
};

} // namespace texgraph
