// The lit combine functions in a generated technique pass (METALLIC_ROUGHNESS and the material extensions'
// SPECULAR_METALLIC_ROUGHNESS, TRANSMITTED_METALLIC_ROUGHNESS, SHEEN, CLEARCOAT): the glTF BRDF
// (image_lighting.glsl) under the frame's image lighting (technique_interface.glsl's frame block, and the
// samplers imageLightingPrefiltered and imageLightingAlbedo the pass declares before including this), at the
// pass's shading normal (CLEARCOAT: or its surface normal, or a normal map of its own: the generated
// coatNormal, where TEXGRAPH_CLEARCOAT is defined). Directions go from the technique's world to the
// map's frame by the frame's environmentFromWorld, a rotation. combine_table.cpp's evaluateLit functions are
// the double-precision twins.
#ifndef TEXGRAPH_TECHNIQUE_IMAGE_LIGHTING_GLSL
#define TEXGRAPH_TECHNIQUE_IMAGE_LIGHTING_GLSL

#include "environment_lookup.glsl"
#include "image_lighting.glsl"

#ifdef TEXGRAPH_PUNCTUAL_LIGHTS
// Punctual light i as it reaches this fragment: the direction to it, and its attenuation (the extension's
// range window over d^2, the spot cone); 0 where it does not reach. One function for every lobe a light
// lights: image_lighting.cpp's sumPunctualLights is the double-precision twin.
float punctualAttenuation(int i, out vec3 toLight) {
    vec4 placed = frame.punctual[4 * i], aimed = frame.punctual[4 * i + 1];
    toLight = -aimed.xyz;
    if (placed.w <= 0.5) return 1.0;
    vec3 offset = placed.xyz - vWorldPosition;
    float distance = length(offset);
    toLight = offset / max(distance, 1e-20);
    float window = aimed.w > 0.0 ? clamp(1.0 - pow(distance / aimed.w, 4.0), 0.0, 1.0) : 1.0;
    float attenuation = window / max(distance * distance, 1e-30);
    if (placed.w > 1.5) {
        vec4 cone = frame.punctual[4 * i + 3];
        float spot = clamp(dot(aimed.xyz, -toLight) * cone.x + cone.y, 0.0, 1.0);
        attenuation *= spot * spot;
    }
    return attenuation;
}

// The frame's punctual lights through the same BRDF, in world space (image_lighting.cpp's
// punctualLightRadiance): the dielectric's F0 colour and specular weight as surfaceRadiance takes them, the
// diffuse lobe scaled by diffuseWeight.
vec3 punctualRadiance(vec3 baseColor, float metallic, float roughness, vec3 dielectricF0,
                      float specularWeight, float diffuseWeight, vec3 n, vec3 toEye) {
    float alpha = max(roughness * roughness, 0.002);
    float a2 = alpha * alpha;
    vec3 f0 = mix(specularWeight * dielectricF0, baseColor, metallic);
    float f90 = specularWeight + (1.0 - specularWeight) * metallic;
    vec3 diffuseColor = diffuseWeight * mix(baseColor, vec3(0.0), metallic);
    vec3 radiance = vec3(0.0);
    int count = min(int(frame.punctualCount.x), TEXGRAPH_MAX_PUNCTUAL_LIGHTS);
    for (int i = 0; i < count; ++i) {
        vec3 toLight;
        float attenuation = punctualAttenuation(i, toLight);
        float nDotL = clamp(dot(n, toLight), 0.0, 1.0);
        if (nDotL <= 0.0 || attenuation <= 0.0) continue;
        float nDotV = clamp(dot(n, toEye), 0.0, 1.0);
        vec3 h = normalize(toLight + toEye);
        float nDotH = clamp(dot(n, h), 0.0, 1.0);
        float vDotH = clamp(dot(toEye, h), 0.0, 1.0);
        vec3 fresnel = f0 + (f90 - f0) * pow(1.0 - vDotH, 5.0);
        float d = nDotH * nDotH * (a2 - 1.0) + 1.0;
        float distribution = a2 / (3.14159265358979 * d * d);
        float ggxV = nDotL * sqrt(nDotV * nDotV * (1.0 - a2) + a2);
        float ggxL = nDotV * sqrt(nDotL * nDotL * (1.0 - a2) + a2);
        float visibility = ggxV + ggxL > 0.0 ? 0.5 / (ggxV + ggxL) : 0.0;
        vec3 diffuse = (1.0 - fresnel) * diffuseColor / 3.14159265358979;
        radiance += (diffuse + fresnel * distribution * visibility) * frame.punctual[4 * i + 2].rgb *
                    attenuation * nDotL;
    }
    return radiance;
}

// What the lights add through a sheen: colour x D_Charlie x V_Neubelt (punctualSheenRadiance).
vec3 punctualSheenRadiance(vec3 color, float roughness, vec3 n, vec3 toEye) {
    vec3 radiance = vec3(0.0);
    float nDotV = clamp(dot(n, toEye), 0.0, 1.0);
    int count = min(int(frame.punctualCount.x), TEXGRAPH_MAX_PUNCTUAL_LIGHTS);
    for (int i = 0; i < count; ++i) {
        vec3 toLight;
        float attenuation = punctualAttenuation(i, toLight);
        float nDotL = clamp(dot(n, toLight), 0.0, 1.0);
        if (nDotL <= 0.0 || attenuation <= 0.0) continue;
        float nDotH = clamp(dot(n, normalize(toLight + toEye)), 0.0, 1.0);
        radiance += color * charlieDistribution(nDotH, roughness) * neubeltVisibility(nDotL, nDotV) *
                    frame.punctual[4 * i + 2].rgb * attenuation * nDotL;
    }
    return radiance;
}
#endif

// Where the frame's lighting is looked up: a world normal and the eye direction in the map's frame.
struct LitSite {
    vec3 n;
    vec3 toEye;
    float nDotV;
};

LitSite litSiteAt(vec3 worldNormal) {
    mat3 toMap = mat3(frame.environmentFromWorld);
    LitSite site;
    site.n = environmentDirection(toMap * worldNormal);
    site.toEye = environmentDirection(toMap * (frame.eyePosition.xyz - vWorldPosition));
    site.nDotV = imageLightingNDotV(site.n, site.toEye);
    return site;
}

// The environment's light at its intensity (frame.imageLighting.z); the punctual lights are not scaled.
vec3 prefilteredAt(vec3 direction, float roughness) {
    return frame.imageLighting.z *
           textureLod(imageLightingPrefiltered, direction, roughness * frame.imageLighting.x).rgb;
}

// The metallic-roughness BRDF with the dielectric's Fresnel given, its diffuse lobe lit by the irradiance or
// (transmitted) by the environment straight through the surface.
vec3 litSurface(vec3 baseColor, float specularWeight, float roughness, float metallic, vec3 dielectricF0,
                bool transmitted) {
    LitSite site = litSiteAt(shadingNormal());
    vec3 prefiltered = prefilteredAt(reflect(-site.toEye, site.n), roughness);
    vec2 albedo = texture(imageLightingAlbedo, vec2(site.nDotV, roughness)).rg;
    vec3 irradiance = frame.imageLighting.z * irradianceAt(frame.irradiance, site.n);
    vec3 diffuseRadiance =
        transmitted ? prefilteredAt(-site.toEye, roughness) : irradiance / 3.14159265358979;
    vec3 radiance = surfaceRadiance(baseColor, metallic, dielectricF0, specularWeight, irradiance,
                                    diffuseRadiance, prefiltered, albedo);
#ifdef TEXGRAPH_PUNCTUAL_LIGHTS
    radiance += punctualRadiance(baseColor, metallic, roughness, dielectricF0, specularWeight,
                                 transmitted ? 0.0 : 1.0, normalize(shadingNormal()),
                                 normalize(frame.eyePosition.xyz - vWorldPosition));
#endif
    return radiance * frame.imageLighting.y;
}

// METALLIC_ROUGHNESS: values x factors (G roughness, B metallic); the factors' red is 1 / the dielectric's
// index of refraction (0: glTF's default 1.5).
vec3 litMetallicRoughness(vec3 baseColor, vec3 values, vec3 factors) {
    float roughness = clamp(values.g * factors.g, 0.0, 1.0);
    float metallic = clamp(values.b * factors.b, 0.0, 1.0);
    return litSurface(baseColor, 1.0, roughness, metallic, vec3(dielectricF0(factors.r)), false);
}

// SPECULAR_ and TRANSMITTED_METALLIC_ROUGHNESS: surface = (specular weight, roughness, metallic).
vec3 litSpecularMetallicRoughness(vec3 baseColor, vec3 surface, vec3 dielectricF0) {
    vec3 s = clamp(surface, 0.0, 1.0);
    return litSurface(baseColor, s.r, s.g, s.b, clamp(dielectricF0, 0.0, 1.0), false);
}
vec3 litTransmittedMetallicRoughness(vec3 baseColor, vec3 surface, vec3 dielectricF0) {
    vec3 s = clamp(surface, 0.0, 1.0);
    return litSurface(baseColor, s.r, s.g, s.b, clamp(dielectricF0, 0.0, 1.0), true);
}

// SHEEN over the radiance below: E x colour x the sheen's albedo fit, the layer below scaled by
// 1 - 0.157 max(colour) (three.js's KHR_materials_sheen).
vec3 litSheen(vec3 below, vec3 color, vec3 roughness) {
    LitSite site = litSiteAt(shadingNormal());
    vec3 irradiance = frame.imageLighting.z * irradianceAt(frame.irradiance, site.n);
    vec3 sheen = irradiance * color * sheenEnvironmentBrdf(site.nDotV, roughness.r);
#ifdef TEXGRAPH_PUNCTUAL_LIGHTS
    sheen += punctualSheenRadiance(color, roughness.r, normalize(shadingNormal()),
                                   normalize(frame.eyePosition.xyz - vWorldPosition));
#endif
    return below * sheenAlbedoScaling(color) + sheen * frame.imageLighting.y;
}

#ifdef TEXGRAPH_CLEARCOAT
// CLEARCOAT over the radiance below: coat = (strength, roughness, the coat's normal: 0 the surface's
// unbumped one, 1 the shading normal, 1/2 its own normal map, whose texel is coatTexel); F0 0.04 and F90 1,
// its split sum without multiple scattering (three.js's KHR_materials_clearcoat).
vec3 litClearcoat(vec3 below, vec3 coat, vec3 coatTexel) {
    float strength = coat.r;
    float roughness = clearcoatRoughness(coat.g);
    vec3 worldNormal = coat.b > 0.75 ? shadingNormal() : coat.b > 0.25 ? coatNormal(coatTexel) : surfaceNormal();
    LitSite site = litSiteAt(worldNormal);
    vec2 albedo = texture(imageLightingAlbedo, vec2(site.nDotV, roughness)).rg;
    vec3 radiance = prefilteredAt(reflect(-site.toEye, site.n), roughness) * (0.04 * albedo.x + albedo.y);
#ifdef TEXGRAPH_PUNCTUAL_LIGHTS
    radiance += punctualRadiance(vec3(0.0), 0.0, roughness, vec3(0.04), 1.0, 0.0, normalize(worldNormal),
                                 normalize(frame.eyePosition.xyz - vWorldPosition));
#endif
    float fresnel = 0.04 + 0.96 * pow(1.0 - site.nDotV, 5.0);
    return below * (1.0 - strength * fresnel) + strength * radiance * frame.imageLighting.y;
}
#endif

#endif
