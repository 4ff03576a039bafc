#version 460
#extension GL_GOOGLE_include_directive : require
// The glTF viewer's materials. TEXGRAPH_CLASSIC 0: the metallic-roughness BRDF of the glTF specification
// (appendix B) lit by the environment: spherical-harmonic irradiance for the diffuse term, the prefiltered
// cube and the directional-albedo table for the specular one (image_lighting.hpp). TEXGRAPH_CLASSIC 1: the
// lecture's techniques on the same material: Blinn-Phong with a gloss map (1 - roughness), an environment
// reflection weighted by metallic, occlusion multiplied in like a light map. Only the slots a variant
// samples are declared (view_analysis.hpp decides them).
#include "include/environment_lookup.glsl"
#include "include/image_lighting.glsl"
#include "include/lighting.glsl"
#include "include/view_interface.glsl"

#ifndef TEXGRAPH_BASE_COLOR_TEXTURE
#define TEXGRAPH_BASE_COLOR_TEXTURE 0
#endif
#ifndef TEXGRAPH_METALLIC_ROUGHNESS_TEXTURE
#define TEXGRAPH_METALLIC_ROUGHNESS_TEXTURE 0
#endif
#ifndef TEXGRAPH_NORMAL_TEXTURE
#define TEXGRAPH_NORMAL_TEXTURE 0
#endif
#ifndef TEXGRAPH_OCCLUSION_TEXTURE
#define TEXGRAPH_OCCLUSION_TEXTURE 0
#endif
#ifndef TEXGRAPH_EMISSIVE_TEXTURE
#define TEXGRAPH_EMISSIVE_TEXTURE 0
#endif
#ifndef TEXGRAPH_SECOND_TEXCOORD
#define TEXGRAPH_SECOND_TEXCOORD 0
#endif
#ifndef TEXGRAPH_TEXTURE_TRANSFORM
#define TEXGRAPH_TEXTURE_TRANSFORM 0
#endif
#ifndef TEXGRAPH_VERTEX_COLOR
#define TEXGRAPH_VERTEX_COLOR 0
#endif
#ifndef TEXGRAPH_ALPHA_MODE
#define TEXGRAPH_ALPHA_MODE 0 // 0 OPAQUE, 1 MASK, 2 BLEND
#endif
#ifndef TEXGRAPH_DOUBLE_SIDED
#define TEXGRAPH_DOUBLE_SIDED 0
#endif
#ifndef TEXGRAPH_UNLIT
#define TEXGRAPH_UNLIT 0
#endif
#ifndef TEXGRAPH_CLASSIC
#define TEXGRAPH_CLASSIC 0
#endif

#if TEXGRAPH_BASE_COLOR_TEXTURE
layout(set = 0, binding = 2) uniform sampler2D baseColorTexture;
#endif
#if TEXGRAPH_METALLIC_ROUGHNESS_TEXTURE
layout(set = 0, binding = 3) uniform sampler2D metallicRoughnessTexture;
#endif
#if TEXGRAPH_NORMAL_TEXTURE
layout(set = 0, binding = 4) uniform sampler2D normalTexture;
#endif
#if TEXGRAPH_OCCLUSION_TEXTURE
layout(set = 0, binding = 5) uniform sampler2D occlusionTexture;
#endif
#if TEXGRAPH_EMISSIVE_TEXTURE
layout(set = 0, binding = 6) uniform sampler2D emissiveTexture;
#endif
#if !TEXGRAPH_UNLIT
layout(set = 0, binding = 7) uniform samplerCube prefilteredEnvironment;
#endif
#if !TEXGRAPH_UNLIT && !TEXGRAPH_CLASSIC
layout(set = 0, binding = 8) uniform sampler2D albedoTable;
#endif

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec4 worldTangent;
layout(location = 3) in vec2 uv0;
layout(location = 4) in vec2 uv1;
layout(location = 5) in vec4 vertexColor;

layout(location = 0) out vec4 outColor;

// The debug views, in the order of view_renderer.hpp's ViewDebug.
const int kDebugNone = 0, kDebugBaseColor = 1, kDebugNormal = 2, kDebugMetallic = 3, kDebugRoughness = 4,
          kDebugOcclusion = 5, kDebugEmissive = 6, kDebugTexCoord0 = 7, kDebugTexCoord1 = 8;

// The texture coordinate a slot reads: its set, then KHR_texture_transform.
vec2 slotCoordinate(int slot) {
    vec2 uv = uv0;
#if TEXGRAPH_SECOND_TEXCOORD
    float set = slot < 4 ? material.texCoordSets[0][slot] : material.texCoordSets[1].x;
    if (set > 0.5) uv = uv1;
#endif
#if TEXGRAPH_TEXTURE_TRANSFORM
    vec3 h = vec3(uv, 1.0);
    uv = vec2(dot(material.transforms[2 * slot].xyz, h), dot(material.transforms[2 * slot + 1].xyz, h));
#endif
    return uv;
}

// glTF's +y-up world to the environment map's +z-up frame (environment_sources.hpp).
vec3 mapDirection(vec3 d) {
    return vec3(d.x, -d.z, d.y);
}

vec3 irradianceAt(vec3 n) {
    return irradianceAt(frame.irradiance, mapDirection(n));
}

void main() {
    int debugView = int(frame.params.z + 0.5);
    vec4 baseColor = material.baseColorFactor;
#if TEXGRAPH_BASE_COLOR_TEXTURE
    baseColor *= texture(baseColorTexture, slotCoordinate(0));
#endif
#if TEXGRAPH_VERTEX_COLOR
    baseColor *= vertexColor;
#endif
#if TEXGRAPH_ALPHA_MODE == 1
    if (baseColor.a < material.alpha.x) discard;
    baseColor.a = 1.0;
#elif TEXGRAPH_ALPHA_MODE == 0
    baseColor.a = 1.0;
#endif
    if (debugView == kDebugBaseColor) { outColor = vec4(baseColor.rgb, 1.0); return; }
    if (debugView == kDebugTexCoord0) { outColor = vec4(fract(uv0), 0.0, 1.0); return; }
    if (debugView == kDebugTexCoord1) { outColor = vec4(fract(uv1), 0.0, 1.0); return; }
#if TEXGRAPH_UNLIT
    outColor = vec4(baseColor.rgb * frame.params.y, baseColor.a);
#else
    vec3 toEye = environmentDirection(frame.eyePosition.xyz - worldPosition);
    // The interpolated normal, or the triangle's own where the mesh gives none usable (a zero normal).
    vec3 n = worldNormal;
    if (!(dot(n, n) > 1e-20)) {
        n = cross(dFdx(worldPosition), dFdy(worldPosition));
        if (dot(n, toEye) < 0.0) n = -n;
    }
    n = environmentDirection(n);
#if TEXGRAPH_NORMAL_TEXTURE
    vec3 t = worldTangent.xyz - n * dot(n, worldTangent.xyz);
    bool tangentUsable = dot(t, t) > 1e-20;
    t = tangentUsable ? normalize(t) : vec3(0.0);
    vec3 b = worldTangent.w * cross(n, t);
#endif
#if TEXGRAPH_DOUBLE_SIDED
    // A back face is lit as the other side of the surface: its whole frame turns over.
    if (!gl_FrontFacing) {
        n = -n;
#if TEXGRAPH_NORMAL_TEXTURE
        t = -t;
        b = -b;
#endif
    }
#endif
#if TEXGRAPH_NORMAL_TEXTURE
    if (tangentUsable) {
        vec3 tangentNormal = texture(normalTexture, slotCoordinate(2)).xyz * 2.0 - 1.0;
        tangentNormal.xy *= material.factors.z;
        n = environmentDirection(mat3(t, b, n) * tangentNormal);
    }
#endif
    float metallic = material.factors.x;
    float roughness = material.factors.y;
#if TEXGRAPH_METALLIC_ROUGHNESS_TEXTURE
    vec4 metallicRoughness = texture(metallicRoughnessTexture, slotCoordinate(1));
    roughness *= metallicRoughness.g;
    metallic *= metallicRoughness.b;
#endif
    roughness = clamp(roughness, 0.0, 1.0);
    metallic = clamp(metallic, 0.0, 1.0);
    float occlusion = 1.0;
#if TEXGRAPH_OCCLUSION_TEXTURE
    occlusion = 1.0 + material.factors.w * (texture(occlusionTexture, slotCoordinate(3)).r - 1.0);
#endif
    vec3 emissive = material.emissive.rgb;
#if TEXGRAPH_EMISSIVE_TEXTURE
    emissive *= texture(emissiveTexture, slotCoordinate(4)).rgb;
#endif
    if (debugView == kDebugNormal) { outColor = vec4(n * 0.5 + 0.5, 1.0); return; }
    if (debugView == kDebugMetallic) { outColor = vec4(vec3(metallic), 1.0); return; }
    if (debugView == kDebugRoughness) { outColor = vec4(vec3(roughness), 1.0); return; }
    if (debugView == kDebugOcclusion) { outColor = vec4(vec3(occlusion), 1.0); return; }
    if (debugView == kDebugEmissive) { outColor = vec4(emissive, 1.0); return; }

    vec3 reflected = reflect(-toEye, n);
#if TEXGRAPH_CLASSIC
    float gloss = 1.0 - roughness;
    // Blinn-Phong's exponent for a GGX roughness (alpha = roughness^2): 2 / alpha^2 - 2, kept in range.
    float alpha = max(roughness * roughness, 0.03);
    float shininess = clamp(2.0 / (alpha * alpha) - 2.0, 1.0, 2048.0);
    LightingTerms light = blinnPhong(n, toEye, frame.lightDirection.xyz, frame.lightColor.rgb,
                                     frame.ambientColor.rgb, gloss, shininess);
    vec3 lit = baseColor.rgb * light.diffuse * occlusion + light.specular;
    // The reflection blurs with roughness, as the gloss map dims the highlight.
    vec3 reflection =
        textureLod(prefilteredEnvironment, mapDirection(reflected), roughness * frame.params.x).rgb * baseColor.rgb;
    vec3 color = mix(lit, reflection * occlusion, metallic) + emissive;
#else
    float nDotV = imageLightingNDotV(n, toEye);
    vec2 albedo = texture(albedoTable, vec2(nDotV, roughness)).rg;
    vec3 prefiltered =
        textureLod(prefilteredEnvironment, mapDirection(reflected), roughness * frame.params.x).rgb;
    vec3 radiance = metallicRoughnessRadiance(baseColor.rgb, metallic, irradianceAt(n), prefiltered, albedo);
    // Occlusion darkens the environment's light only; emission is the surface's own.
    vec3 color = radiance * occlusion + emissive;
#endif
    outColor = vec4(color * frame.params.y, baseColor.a);
#endif
}
