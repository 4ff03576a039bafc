// The interface between the technique renderer and the shaders it generates: frame uniforms (binding 0), the
// per-pass stage uniforms (binding 1), per-draw push constants, and the varyings every technique pass shares.
// The C++ mirror is engine/src/shaders/technique_interface.hpp (vec4/mat4 only, so std140 needs no padding).
#ifndef TEXGRAPH_TECHNIQUE_INTERFACE_GLSL
#define TEXGRAPH_TECHNIQUE_INTERFACE_GLSL

#define TEXGRAPH_MAX_STAGE_SLOTS 32
#define TEXGRAPH_FIRST_UNIT_BINDING 2 // then one binding per texture unit, then the targets a pass reads
#define TEXGRAPH_MAX_PUNCTUAL_LIGHTS 8 // image_lighting.hpp's kMaxPunctualLights

layout(set = 0, binding = 0, std140) uniform FrameBlock {
    mat4 viewProjection;
    mat4 view;
    vec4 eyePosition;    // world space
    vec4 lightDirection; // world space: w = 0 the direction towards the light, w = 1 its position
    vec4 lightColor;     // diffuse
    vec4 ambientColor;
    vec4 lightSpecular;
    // Image-based lighting (METALLIC_ROUGHNESS): world to the environment map's frame, the irradiance's
    // nine coefficients, x: the prefiltered cube's levels - 1, y: exposure.
    mat4 environmentFromWorld;
    vec4 irradiance[9];
    vec4 imageLighting;
    // KHR_lights_punctual lights, four vec4 each: position and type (0 directional, 1 point, 2 spot),
    // direction and range (0: infinite), colour x intensity, the spot cone's scale and offset; x of
    // punctualCount: how many.
    vec4 punctual[4 * TEXGRAPH_MAX_PUNCTUAL_LIGHTS];
    vec4 punctualCount;
} frame;

struct StageUniforms {
    mat4 textureMatrix;
    vec4 constant;  // TEXTURE_ENV_COLOR
    vec4 planes[4]; // texgen planes s, t, r, q (EYE_LINEAR: already in eye space)
};

layout(set = 0, binding = 1, std140) uniform PassBlock {
    StageUniforms stages[TEXGRAPH_MAX_STAGE_SLOTS];
    vec4 materialDiffuse;
    vec4 materialSpecular; // rgb specular, a shininess
    vec4 alphaTest;        // x: reference
    vec4 bump;             // x: the bump map's range
    vec4 displacement;     // x: scale, y: tessellation level
} pass;

layout(push_constant, std430) uniform DrawBlock {
    mat4 model;
} draw;

#endif
