// The interface between the glTF viewer and its shaders (shaders/view.vert, view.frag): the frame's block
// (binding 0), the material's block (binding 1, one slice of a buffer of all materials per draw) and the
// model matrix as a push constant. The C++ mirror is engine/src/view/view_interface.hpp; only vec4 and
// mat4 members, so std140 and the C++ layout agree without padding.
#ifndef TEXGRAPH_VIEW_INTERFACE_GLSL
#define TEXGRAPH_VIEW_INTERFACE_GLSL

layout(set = 0, binding = 0, std140) uniform ViewFrameBlock {
    mat4 viewProjection;
    vec4 eyePosition;       // xyz world position of the camera (glTF frame, +y up)
    vec4 irradiance[9];     // rgb: cosine-convolved spherical harmonics of the environment (map frame)
    vec4 lightDirection;    // classic shading: xyz unit vector towards the light (glTF frame)
    vec4 lightColor;        // classic shading: rgb
    vec4 ambientColor;      // classic shading: rgb
    vec4 params;            // x: prefiltered levels - 1, y: exposure, z: debug view, w: unused
} frame;

layout(set = 0, binding = 1, std140) uniform ViewMaterialBlock {
    vec4 baseColorFactor;
    vec4 emissive;          // rgb, emissive strength applied
    vec4 factors;           // metallic, roughness, normal scale, occlusion strength
    vec4 alpha;             // x: alpha cutoff
    vec4 texCoordSets[2];   // the set each slot reads (0 or 1): slots 0-3 in [0], slot 4 in [1].x
    vec4 transforms[10];    // per slot, the two rows of KHR_texture_transform's affine matrix
} material;

layout(push_constant, std430) uniform ViewDrawBlock {
    mat4 model;
} draw;

#endif
