// Compares texgraph's renders of a technique, in every form and intermediate precision, with the OpenGL
// oracle's, on the same mesh, camera and texels, all read from RGBA8 UNORM framebuffers.
#pragma once

#include "gl_oracle.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/engine.hpp"
#include "texgraph/reference_quad.hpp"
#include "texgraph/shader_compiler.hpp"

#include <string>

namespace texgraph::testing {

struct OracleScene {
    MeshData mesh;
    glm::mat4 model{1.0f};
    Camera camera;
    std::uint32_t width = 32, height = 32;
    glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f};
    bool silhouettes = false; // a mesh seen in perspective: pixels next to its outline are not compared
};

// makePlane(1, uvMin, uvMax) under Camera::orthographicOverSquare(), as referenceTechniqueQuad draws it.
OracleScene quadScene(const QuadView& quad);
// A UV sphere and a torus, seen in perspective from above the xz plane, filling most of the image.
OracleScene sphereScene(std::uint32_t size = 64);
OracleScene torusScene(std::uint32_t size = 64);

// Bounds in 1/255 against the GL render, per form; `fraction` of the compared pixels may exceed the bound
// (never `hardFail`).
struct OracleBounds {
    double multitexture = 1.0;
    double multipass32 = 1.0;
    double multipass16 = 1.0;
    double multipass8 = 1.0;
    double fraction = 0.0;
    double hardFail = -1.0; // < 0: the bound itself
};

// Renders `technique` with GL and with texgraph (MULTITEXTURE; MULTIPASS through RGBA32F, RGBA16F, RGBA8),
// prints every comparison's figures, expects each within its bound, and writes the GL image (and, on a
// failure, texgraph | GL | difference) under <test output>/gl-oracle/. With `varies`, the GL image must not
// be one flat colour over the compared pixels.
void expectEngineMatchesGl(Engine& engine, const std::string& name, const Technique& technique,
                           const OracleScene& scene, const OracleBounds& bounds, bool varies = true);

} // namespace texgraph::testing
