// The interface between the engine and its mesh shaders: one scene uniform block (binding 0), a per-draw push
// constant block, and the texture at binding 1. The C++ mirror is engine/src/execution/scene_interface.hpp;
// both use std140/std430-compatible layouts of vec4 and mat4 only, so no padding rules can differ.
#ifndef TEXGRAPH_SCENE_INTERFACE_GLSL
#define TEXGRAPH_SCENE_INTERFACE_GLSL

layout(set = 0, binding = 0, std140) uniform SceneBlock {
    mat4 viewProjection;
    vec4 eyePosition;     // xyz world position of the camera
    vec4 lightDirection;  // xyz unit vector towards a directional light
    vec4 lightColor;      // rgb radiance-like scale
    vec4 ambientColor;    // rgb
} scene;

layout(push_constant, std430) uniform DrawBlock {
    mat4 model;
    vec4 uvTransform;     // xy scale, zw offset applied to uv0
    vec4 material;        // x specular strength, y shininess
} draw;

#endif
