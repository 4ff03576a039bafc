// METALLIC_ROUGHNESS in a generated technique pass: the glTF BRDF (image_lighting.glsl) under the frame's
// image lighting (technique_interface.glsl's frame block, and the samplers imageLightingPrefiltered and
// imageLightingAlbedo the pass declares before including this), at the pass's shading normal. Directions go
// from the technique's world to the map's frame by the frame's environmentFromWorld, a rotation.
#ifndef TEXGRAPH_TECHNIQUE_IMAGE_LIGHTING_GLSL
#define TEXGRAPH_TECHNIQUE_IMAGE_LIGHTING_GLSL

#include "environment_lookup.glsl"
#include "image_lighting.glsl"

#ifdef TEXGRAPH_PUNCTUAL_LIGHTS
// The frame's punctual lights through the same BRDF, in world space: image_lighting.cpp's
// punctualLightRadiance is the double-precision twin.
vec3 punctualRadiance(vec3 baseColor, float metallic, float roughness, float inverseIor, vec3 n, vec3 toEye) {
    float alpha = max(roughness * roughness, 0.002);
    float a2 = alpha * alpha;
    vec3 f0 = mix(vec3(dielectricF0(inverseIor)), baseColor, metallic);
    vec3 diffuseColor = mix(baseColor, vec3(0.0), metallic);
    vec3 radiance = vec3(0.0);
    int count = min(int(frame.punctualCount.x), TEXGRAPH_MAX_PUNCTUAL_LIGHTS);
    for (int i = 0; i < count; ++i) {
        vec4 placed = frame.punctual[4 * i], aimed = frame.punctual[4 * i + 1];
        vec3 toLight = -aimed.xyz;
        float attenuation = 1.0;
        if (placed.w > 0.5) {
            vec3 offset = placed.xyz - vWorldPosition;
            float distance = length(offset);
            toLight = offset / max(distance, 1e-20);
            float window = aimed.w > 0.0 ? clamp(1.0 - pow(distance / aimed.w, 4.0), 0.0, 1.0) : 1.0;
            attenuation = window / max(distance * distance, 1e-30);
            if (placed.w > 1.5) {
                vec4 cone = frame.punctual[4 * i + 3];
                float spot = clamp(dot(aimed.xyz, -toLight) * cone.x + cone.y, 0.0, 1.0);
                attenuation *= spot * spot;
            }
        }
        float nDotL = clamp(dot(n, toLight), 0.0, 1.0);
        if (nDotL <= 0.0 || attenuation <= 0.0) continue;
        float nDotV = clamp(dot(n, toEye), 0.0, 1.0);
        vec3 h = normalize(toLight + toEye);
        float nDotH = clamp(dot(n, h), 0.0, 1.0);
        float vDotH = clamp(dot(toEye, h), 0.0, 1.0);
        vec3 fresnel = f0 + (1.0 - f0) * pow(1.0 - vDotH, 5.0);
        float d = nDotH * nDotH * (a2 - 1.0) + 1.0;
        float distribution = a2 / (3.14159265358979 * d * d);
        float ggxV = nDotL * sqrt(nDotV * nDotV * (1.0 - a2) + a2);
        float ggxL = nDotV * sqrt(nDotL * nDotL * (1.0 - a2) + a2);
        float visibility = ggxV + ggxL > 0.0 ? 0.5 / (ggxV + ggxL) : 0.0;
        vec3 diffuse = (1.0 - fresnel) * diffuseColor / 3.14159265358979;
        radiance += (diffuse + fresnel * distribution * visibility) * frame.punctual[4 * i + 2].rgb * attenuation *
                    nDotL;
    }
    return radiance;
}
#endif

vec3 litMetallicRoughness(vec3 baseColor, vec3 values, vec3 factors) {
    float roughness = clamp(values.g * factors.g, 0.0, 1.0);
    float metallic = clamp(values.b * factors.b, 0.0, 1.0);
    mat3 toMap = mat3(frame.environmentFromWorld);
    vec3 n = environmentDirection(toMap * shadingNormal());
    vec3 toEye = environmentDirection(toMap * (frame.eyePosition.xyz - vWorldPosition));
    float nDotV = imageLightingNDotV(n, toEye);
    // The environment's light at its intensity (frame.imageLighting.z); the punctual lights are not scaled.
    float intensity = frame.imageLighting.z;
    vec3 prefiltered = intensity *
        textureLod(imageLightingPrefiltered, reflect(-toEye, n), roughness * frame.imageLighting.x).rgb;
    vec2 albedo = texture(imageLightingAlbedo, vec2(nDotV, roughness)).rg;
    vec3 irradiance = intensity * irradianceAt(frame.irradiance, n);
    // The factors' red is 1 / the dielectric's index of refraction (0: glTF's default 1.5).
    vec3 radiance =
        metallicRoughnessRadiance(baseColor, metallic, irradiance, prefiltered, albedo, factors.r);
#ifdef TEXGRAPH_PUNCTUAL_LIGHTS
    vec3 worldNormal = normalize(shadingNormal());
    radiance += punctualRadiance(baseColor, metallic, roughness, factors.r, worldNormal,
                                 normalize(frame.eyePosition.xyz - vWorldPosition));
#endif
    return radiance * frame.imageLighting.y;
}

#endif
