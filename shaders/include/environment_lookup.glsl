// Where a world-space direction lands in a sphere, lat/long or paraboloid map (and a cube map's lookup
// vector): the shader side of environment_map.hpp, whose double-precision formulas the tests hold these to.
// Every input gives a finite coordinate, as there. Needs nothing from the technique interface, so that
// passes other than techniques' (environment conversion) use it too.
#ifndef TEXGRAPH_ENVIRONMENT_LOOKUP_GLSL
#define TEXGRAPH_ENVIRONMENT_LOOKUP_GLSL

// Unit length; +z for a zero, infinite or NaN direction (every comparison with NaN fails).
vec3 environmentDirection(vec3 r) {
    float lengthSquared = dot(r, r);
    return lengthSquared > 1e-30 && lengthSquared < 1e30 ? r * inversesqrt(lengthSquared) : vec3(0.0, 0.0, 1.0);
}

// A disc image's point (x along s, y up the image) as a texture coordinate.
vec4 environmentDiscCoordinate(vec2 point) {
    return vec4(0.5 * (point.x + 1.0), 0.5 * (1.0 - point.y), 0.0, 1.0);
}

vec4 environmentCube(vec3 r) {
    return vec4(environmentDirection(r), 1.0);
}

// The mirror ball seen from +z: m = 2 |R + (0, 0, 1)|; at m = 0 (R = (0, 0, -1)) the whole rim is the answer.
vec4 environmentSphere(vec3 r) {
    r = environmentDirection(r);
    float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    if (!(m > 1e-20)) return vec4(1.0, 0.5, 0.0, 1.0);
    vec2 point = 2.0 * r.xy / m;
    float radius = length(point);
    return environmentDiscCoordinate(radius > 1.0 ? point / radius : point);
}

// The lecture's 1976 form, top row the +z pole; GLSL's atan(y, x) is undefined at the poles: s = 1/2 there.
vec4 environmentLatLong(vec3 r) {
    r = environmentDirection(r);
    float azimuth = (r.x == 0.0 && r.y == 0.0) ? 0.0 : atan(r.y, r.x);
    return vec4(0.5 * (1.0 + azimuth / 3.14159265358979), 0.5 * (1.0 - r.z), 0.0, 1.0);
}

// One paraboloid's coordinate whatever the side of R (layer 0 front, 1 back); directions that face the other
// map land outside the disc, towards the image's corners.
vec4 environmentParaboloid(vec3 r, int layer) {
    r = environmentDirection(r);
    float towards = layer == 0 ? r.z : -r.z;
    vec2 point = r.xy / max(1.0 + towards, 1e-6);
    float radius = length(point);
    // Past the rim the point slides to the image's corner in its quadrant (environment_map.cpp says why).
    vec2 corner = vec2(point.x < 0.0 ? -1.0 : 1.0, point.y < 0.0 ? -1.0 : 1.0);
    if (!(radius > 0.0) && towards < 0.0) return environmentDiscCoordinate(corner);
    if (radius > 1.0) point = mix(point / radius, corner, min(1.0, (radius - 1.0) / 0.25));
    return environmentDiscCoordinate(point);
}

// The screen-space step of a lat/long coordinate `st` to give textureGrad in place of the implicit one. Across
// the seam s jumps by a whole turn between neighbouring pixels, and towards the poles its step grows without
// bound as the rows' circles shrink; either way the implicit level is the coarsest (a blurred line down the
// seam, a blurred disc at each pole). Here s's step is taken the short way round and is no larger than the
// angle the pixel's step covers on the sphere, as a share of the full turn (the step in s that angle makes
// on the equator): the level the pixel's footprint asks for. t's step is as it is.
vec2 latLongGradients(vec2 st, vec2 step) {
    step.x -= round(step.x);
    float z = 1.0 - 2.0 * st.y;
    float angle = sqrt(step.x * step.x * 4.0 * 3.14159265358979 * 3.14159265358979 * max(0.0, 1.0 - z * z) +
                       4.0 * step.y * step.y / max(1e-6, 1.0 - z * z));
    float limit = angle / (2.0 * 3.14159265358979);
    return vec2(clamp(step.x, -limit, limit), step.y);
}

#endif
