// Environment-map indexing of a technique's surface in world space: R = 2 (N . V) N - V, turned back from eye
// space, and where it lands in each map (environment_lookup.glsl).
#ifndef TEXGRAPH_ENVIRONMENT_GLSL
#define TEXGRAPH_ENVIRONMENT_GLSL

#include "environment_lookup.glsl"

// The reflected view ray in world space: texgen's eye-space reflection turned back by the view's rotation.
vec3 environmentReflection(vec3 eyePosition, vec3 eyeNormal) {
    return transpose(mat3(frame.view)) * texgenReflection(eyePosition, eyeNormal);
}

#endif
