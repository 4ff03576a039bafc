// The tone curves of texgraph/tone_map.hpp, applied to linear light drawn at its exposure; TONE_MAPPER is
// the table's glslIndex (0 none, 1 Khronos PBR Neutral, 2 ACES filmic, 3 AgX). tone_map.cpp holds the
// double-precision twin of each.
#ifndef TEXGRAPH_TONE_MAP_GLSL
#define TEXGRAPH_TONE_MAP_GLSL

vec3 toneMapNeutral(vec3 color) {
    const float startCompression = 0.8 - 0.04;
    const float desaturation = 0.15;
    float lowest = min(color.r, min(color.g, color.b));
    float offset = lowest < 0.08 ? lowest - 6.25 * lowest * lowest : 0.04;
    color -= offset;
    float peak = max(color.r, max(color.g, color.b));
    if (peak < startCompression) return color;
    const float d = 1.0 - startCompression;
    float newPeak = 1.0 - d * d / (peak + d - startCompression);
    color *= newPeak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
    return mix(color, vec3(newPeak), g);
}

vec3 toneMapAces(vec3 color) {
    const mat3 inputMatrix = mat3(vec3(0.59719, 0.07600, 0.02840), vec3(0.35458, 0.90834, 0.13383),
                                  vec3(0.04823, 0.01566, 0.83777));
    const mat3 outputMatrix = mat3(vec3(1.60475, -0.10208, -0.00327), vec3(-0.53108, 1.10813, -0.07276),
                                   vec3(-0.07367, -0.00605, 1.07602));
    vec3 v = inputMatrix * (color / 0.6);
    vec3 a = v * (v + 0.0245786) - 0.000090537;
    vec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
    return outputMatrix * (a / b);
}

vec3 agxContrast(vec3 x) {
    vec3 x2 = x * x;
    vec3 x4 = x2 * x2;
    return 15.5 * x4 * x2 - 40.14 * x4 * x + 31.96 * x4 - 6.868 * x2 * x + 0.4298 * x2 + 0.1191 * x - 0.00232;
}

vec3 toneMapAgx(vec3 color) {
    const mat3 rec2020ToSrgb = transpose(mat3(vec3(1.6605, -0.5876, -0.0728), vec3(-0.1246, 1.1329, -0.0083),
                                              vec3(-0.0182, -0.1006, 1.1187)));
    const mat3 inset = mat3(vec3(0.856627153315983, 0.137318972929847, 0.11189821299995),
                            vec3(0.0951212405381588, 0.761241990602591, 0.0767994186031903),
                            vec3(0.0482516061458583, 0.101439036467562, 0.811302368396859));
    const mat3 outsetInverse = mat3(vec3(0.899796955911611, 0.11142098895748, 0.11142098895748),
                                    vec3(0.0871996192028351, 0.875575586156966, 0.0871996192028349),
                                    vec3(0.013003424885555, 0.0130034248855548, 0.801379391839686));
    const float minEv = -12.47393, maxEv = 4.026069;
    vec3 v = max(inverse(rec2020ToSrgb) * color, vec3(0.0));
    v = max(inset * v, vec3(1e-10));
    v = clamp((log2(v) - minEv) / (maxEv - minEv), 0.0, 1.0);
    v = inverse(outsetInverse) * agxContrast(v);
    v = pow(max(v, vec3(0.0)), vec3(2.2));
    return rec2020ToSrgb * v;
}

vec3 toneMap(vec3 linear) {
    vec3 color = max(linear, vec3(0.0));
#if TONE_MAPPER == 1
    color = toneMapNeutral(color);
#elif TONE_MAPPER == 2
    color = toneMapAces(color);
#elif TONE_MAPPER == 3
    color = toneMapAgx(color);
#endif
    return clamp(color, 0.0, 1.0);
}

#endif
