#version 460
#extension GL_GOOGLE_include_directive : require
// Transforms the engine's standard vertex into world space for per-pixel shading.
#include "include/scene_interface.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 3) in vec2 inUv0;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 uv0;

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
    worldPosition = world.xyz;
    // The inverse transpose keeps normals perpendicular under non-uniform scale.
    worldNormal = transpose(inverse(mat3(draw.model))) * inNormal;
    uv0 = inUv0 * draw.uvTransform.xy + draw.uvTransform.zw;
    gl_Position = scene.viewProjection * world;
}
