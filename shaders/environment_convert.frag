#version 450
// One texel of an environment map of kind TO_KIND made from up to four maps of kind FROM_KIND (0 cube,
// 1 sphere, 2 lat/long, 3 dual paraboloid; environment_map.hpp): the mean over samples x samples points of
// the texel of the weighted sum of the sources' lookups in the point's direction. With a proxy box, each
// source is a probe captured at its own point and is looked up towards where the direction from the target
// point meets the box (the parallax warp), not in the direction itself. Texels outside a disc image take
// the rim colour on their way out from the centre, with alpha 0, as makeEnvironmentImages does on the CPU.
#include "include/environment_lookup.glsl"

layout(set = 0, binding = 0, std140) uniform ConvertBlock {
    vec4 weights;   // of sources 0 to 3
    vec4 probes[4]; // xyz: where each source was captured (used with the proxy box)
    vec4 target;    // xyz: where the made map stands; w: 1 to warp by the proxy box
    vec4 boxMin;
    vec4 boxMax;
    vec4 faceMajor; // a cube destination's layer: its axes (cube_faces.hpp's table)
    vec4 faceS;
    vec4 faceT;
    ivec4 layout_;  // x: destination layer, y: samples per side, zw: destination layer size
} convert;

#if FROM_KIND == 0
layout(set = 0, binding = 1) uniform samplerCube sources[4];
#else
layout(set = 0, binding = 1) uniform sampler2D sources[4];
layout(set = 0, binding = 5) uniform sampler2D backSources[4]; // the paraboloids' back maps
#endif

layout(location = 0) out vec4 outColor;

vec3 lookUp(int source, vec3 r) {
#if FROM_KIND == 0
    return texture(sources[source], r).rgb;
#elif FROM_KIND == 1
    return texture(sources[source], environmentSphere(r).xy).rgb;
#elif FROM_KIND == 2
    return texture(sources[source], environmentLatLong(r).xy).rgb;
#else
    r = environmentDirection(r);
    return r.z >= 0.0 ? texture(sources[source], environmentParaboloid(r, 0).xy).rgb
                      : texture(backSources[source], environmentParaboloid(r, 1).xy).rgb;
#endif
}

// Where the ray from the target point along `r` leaves the proxy box (the target is inside it).
vec3 boxExit(vec3 r) {
    vec3 origin = convert.target.xyz;
    vec3 far = max((convert.boxMax.xyz - origin) / r, (convert.boxMin.xyz - origin) / r);
    float distance = min(min(far.x, far.y), far.z);
    return origin + max(distance, 0.0) * r;
}

vec3 radiance(vec3 r) {
    vec3 sum = vec3(0.0);
    vec3 exit = convert.target.w > 0.5 ? boxExit(r) : vec3(0.0);
    for (int i = 0; i < 4; ++i) {
        if (convert.weights[i] == 0.0) continue;
        vec3 towards = convert.target.w > 0.5 ? exit - convert.probes[i].xyz : r;
        sum += convert.weights[i] * lookUp(i, towards);
    }
    return sum;
}

// The direction a destination coordinate stands for; false outside a disc image.
bool directionAt(vec2 st, out vec3 r) {
    vec2 p = vec2(2.0 * st.x - 1.0, 1.0 - 2.0 * st.y);
    float rr = dot(p, p);
#if TO_KIND == 0
    r = normalize(convert.faceMajor.xyz + (2.0 * st.x - 1.0) * convert.faceS.xyz +
                  (2.0 * st.y - 1.0) * convert.faceT.xyz);
    return true;
#elif TO_KIND == 1
    // The mirror ball's normal at the image point reflects the view ray (0, 0, -1).
    vec3 normal = vec3(p, sqrt(max(0.0, 1.0 - rr)));
    r = normalize(2.0 * normal.z * normal - vec3(0.0, 0.0, 1.0));
    return rr <= 1.0;
#elif TO_KIND == 2
    float azimuth = 3.14159265358979 * (2.0 * st.x - 1.0);
    float z = clamp(1.0 - 2.0 * st.y, -1.0, 1.0);
    float ring = sqrt(max(0.0, 1.0 - z * z));
    r = vec3(ring * cos(azimuth), ring * sin(azimuth), z);
    return true;
#else
    vec3 front = vec3(2.0 * p, 1.0 - rr) / (1.0 + rr);
    r = convert.layout_.x == 0 ? front : vec3(front.xy, -front.z);
    return rr <= 1.0;
#endif
}

void main() {
    int samples = convert.layout_.y;
    vec2 size = vec2(convert.layout_.zw);
    vec2 texel = floor(gl_FragCoord.xy);
    vec3 sum = vec3(0.0);
    int count = 0;
    for (int j = 0; j < samples; ++j)
        for (int i = 0; i < samples; ++i) {
            vec2 st = (texel + (vec2(i, j) + 0.5) / float(samples)) / size;
            vec3 r;
            if (directionAt(st, r)) {
                sum += radiance(r);
                ++count;
            }
        }
    if (count > 0) {
        outColor = vec4(sum / float(count), 1.0);
        return;
    }
    vec2 centre = (texel + 0.5) / size - 0.5;
    float radius = length(centre);
    vec2 rim = radius > 0.0 ? vec2(0.5) + centre * (0.5 / radius) * (1.0 - 1e-6) : vec2(0.5);
    vec3 r;
    directionAt(rim, r);
    outColor = vec4(radiance(r), 0.0);
}
