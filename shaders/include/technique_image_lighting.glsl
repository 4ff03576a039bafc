// METALLIC_ROUGHNESS in a generated technique pass: the glTF BRDF (image_lighting.glsl) under the frame's
// image lighting (technique_interface.glsl's frame block, and the samplers imageLightingPrefiltered and
// imageLightingAlbedo the pass declares before including this), at the pass's shading normal. Directions go
// from the technique's world to the map's frame by the frame's environmentFromWorld, a rotation.
#ifndef TEXGRAPH_TECHNIQUE_IMAGE_LIGHTING_GLSL
#define TEXGRAPH_TECHNIQUE_IMAGE_LIGHTING_GLSL

#include "environment_lookup.glsl"
#include "image_lighting.glsl"

vec3 litMetallicRoughness(vec3 baseColor, vec3 values, vec3 factors) {
    float roughness = clamp(values.g * factors.g, 0.0, 1.0);
    float metallic = clamp(values.b * factors.b, 0.0, 1.0);
    mat3 toMap = mat3(frame.environmentFromWorld);
    vec3 n = environmentDirection(toMap * shadingNormal());
    vec3 toEye = environmentDirection(toMap * (frame.eyePosition.xyz - vWorldPosition));
    float nDotV = imageLightingNDotV(n, toEye);
    vec3 prefiltered =
        textureLod(imageLightingPrefiltered, reflect(-toEye, n), roughness * frame.imageLighting.x).rgb;
    vec2 albedo = texture(imageLightingAlbedo, vec2(nDotV, roughness)).rg;
    return metallicRoughnessRadiance(baseColor, metallic, irradianceAt(frame.irradiance, n), prefiltered,
                                     albedo) *
           frame.imageLighting.y;
}

#endif
