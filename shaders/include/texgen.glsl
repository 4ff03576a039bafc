// Texture coordinate generation (glTexGen), evaluated per vertex or per fragment with the same functions.
#ifndef TEXGRAPH_TEXGEN_GLSL
#define TEXGRAPH_TEXGEN_GLSL

// OBJECT_LINEAR and EYE_LINEAR: one plane per coordinate. A zero q plane means q is not generated (q = 1),
// as with GL's default of generating only s and t.
vec4 texgenLinear(vec4 s, vec4 t, vec4 r, vec4 q, vec4 position) {
    float qValue = (q == vec4(0.0)) ? 1.0 : dot(q, position);
    return vec4(dot(s, position), dot(t, position), dot(r, position), qValue);
}

// The unit eye-space normal. A normal without a usable length (zero, denormal or overflowing when squared:
// a mesh without normals, a degenerate average) faces the viewer instead of turning into NaN, in both
// evaluations (a vertex has no face to take a normal from). The reference's texCoordAt has the same rule.
vec3 texgenNormal(vec3 eyePosition, vec3 eyeNormal) {
    float lengthSquared = dot(eyeNormal, eyeNormal);
    return lengthSquared > 1e-30 && lengthSquared < 1e30 ? eyeNormal * inversesqrt(lengthSquared)
                                                         : -normalize(eyePosition);
}

// The eye-space reflection of the view direction: u - 2 n (n . u), u from the eye to the point.
vec3 texgenReflection(vec3 eyePosition, vec3 eyeNormal) {
    vec3 u = normalize(eyePosition);
    vec3 n = texgenNormal(eyePosition, eyeNormal);
    return u - 2.0 * n * dot(n, u);
}

// SPHERE_MAP: m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2); m -> 0 as r -> (0,0,-1), the rim of the sphere image.
vec4 texgenSphereMap(vec3 eyePosition, vec3 eyeNormal) {
    vec3 r = texgenReflection(eyePosition, eyeNormal);
    float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    return vec4(r.x / m + 0.5, r.y / m + 0.5, 0.0, 1.0);
}

vec4 texgenReflectionMap(vec3 eyePosition, vec3 eyeNormal) {
    return vec4(texgenReflection(eyePosition, eyeNormal), 1.0);
}

vec4 texgenNormalMap(vec3 eyePosition, vec3 eyeNormal) {
    return vec4(texgenNormal(eyePosition, eyeNormal), 1.0);
}

#endif
