// The lit primary colour of a technique: the material under one directional light plus ambient (Blinn-Phong),
// clamped as fixed-function lighting was. Evaluated per vertex or per fragment.
#ifndef TEXGRAPH_TECHNIQUE_LIGHTING_GLSL
#define TEXGRAPH_TECHNIQUE_LIGHTING_GLSL

#include "lighting.glsl"

// weights.x scales the diffuse term (ambient + Lambert, carrying the material's alpha), weights.y the
// specular term: (1, 1) is the whole lit colour, (1, 0) and (0, 1) its terms (PrimaryColorInfo). The
// specular term alone has alpha 1, so that modulating or adding it with GL's ADD env mode (whose alpha is a
// product) leaves alpha alone.
// `diffuse` is the material's diffuse (and ambient) colour: pass.materialDiffuse, or the vertex colour with
// COLOR_MATERIAL. The light is frame.lightDirection: w = 0 the direction towards it, w = 1 its position.
vec4 litColor(vec3 worldPosition, vec3 worldNormal, vec2 weights, vec4 diffuse) {
    vec3 toEye = normalize(frame.eyePosition.xyz - worldPosition);
    vec3 toLight = frame.lightDirection.w == 0.0 ? frame.lightDirection.xyz
                                                 : normalize(frame.lightDirection.xyz - worldPosition);
    // A normal without a usable length (a mesh without normals) faces the viewer rather than lighting as NaN:
    // per vertex there is no face to take one from; per pixel the caller passes shadingNormal(), which falls
    // back to the triangle's own.
    float lengthSquared = dot(worldNormal, worldNormal);
    vec3 normal = lengthSquared > 1e-30 && lengthSquared < 1e30 ? worldNormal * inversesqrt(lengthSquared) : toEye;
    vec2 factors = blinnPhongFactors(normal, toEye, toLight, pass.materialSpecular.a);
    vec3 color = weights.x * diffuse.rgb * (frame.ambientColor.rgb + frame.lightColor.rgb * factors.x) +
                 weights.y * pass.materialSpecular.rgb * (frame.lightSpecular.rgb * factors.y);
    return clamp(vec4(color, weights.x > 0.0 ? diffuse.a : 1.0), 0.0, 1.0);
}

#endif
