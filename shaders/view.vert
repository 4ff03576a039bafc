#version 460
#extension GL_GOOGLE_include_directive : require
// The glTF viewer's vertex stage: every attribute of the engine's vertex to world space. One variant for
// every material, since the vertex layout is shared and the fragment variants decide what is read.
#include "include/view_interface.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv0;
layout(location = 4) in vec2 inUv1;
layout(location = 5) in vec4 inColor;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec4 worldTangent;
layout(location = 3) out vec2 uv0;
layout(location = 4) out vec2 uv1;
layout(location = 5) out vec4 vertexColor;

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
    worldPosition = world.xyz;
    mat3 linear = mat3(draw.model);
    // The inverse transpose keeps normals perpendicular under non-uniform scale; tangents are surface
    // directions and transform with the matrix itself.
    worldNormal = transpose(inverse(linear)) * inNormal;
    worldTangent = vec4(linear * inTangent.xyz, inTangent.w);
    uv0 = inUv0;
    uv1 = inUv1;
    vertexColor = inColor;
    gl_Position = frame.viewProjection * world;
}
