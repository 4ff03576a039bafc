// The lit primary colour of a technique: the material under one directional light plus ambient (Blinn-Phong),
// clamped as fixed-function lighting was. Evaluated per vertex or per fragment.
#ifndef TEXGRAPH_TECHNIQUE_LIGHTING_GLSL
#define TEXGRAPH_TECHNIQUE_LIGHTING_GLSL

#include "lighting.glsl"

vec4 litColor(vec3 worldPosition, vec3 worldNormal) {
    vec3 normal = normalize(worldNormal);
    vec3 toEye = normalize(frame.eyePosition.xyz - worldPosition);
    LightingTerms terms = blinnPhong(normal, toEye, frame.lightDirection.xyz, frame.lightColor.rgb,
                                     frame.ambientColor.rgb, 1.0, pass.materialSpecular.a);
    vec3 color = pass.materialDiffuse.rgb * terms.diffuse + pass.materialSpecular.rgb * terms.specular;
    return clamp(vec4(color, pass.materialDiffuse.a), 0.0, 1.0);
}

#endif
