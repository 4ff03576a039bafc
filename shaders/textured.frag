#version 460
#extension GL_GOOGLE_include_directive : require
// One texture on a surface, modulated by Blinn-Phong lighting when TEXGRAPH_LIT is 1, or shown as is.
#include "include/scene_interface.glsl"
#include "include/lighting.glsl"

#ifndef TEXGRAPH_LIT
#define TEXGRAPH_LIT 1
#endif

layout(set = 0, binding = 1) uniform sampler2D surfaceTexture;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv0;

layout(location = 0) out vec4 outColor;

void main() {
    vec4 texel = texture(surfaceTexture, uv0);
#if TEXGRAPH_LIT
    vec3 normal = normalize(worldNormal);
    vec3 toEye = normalize(scene.eyePosition.xyz - worldPosition);
    LightingTerms light = blinnPhong(normal, toEye, scene.lightDirection.xyz, scene.lightColor.rgb,
                                     scene.ambientColor.rgb, draw.material.x, draw.material.y);
    outColor = vec4(texel.rgb * light.diffuse + light.specular, texel.a);
#else
    outColor = texel;
#endif
}
