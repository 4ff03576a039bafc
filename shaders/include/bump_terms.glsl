// The geometry terms of Blinn's bump mapping, per vertex: with n the unit normal and Ou, Ov the surface's
// derivatives by u and v, s (n x Ov) / |Ou x Ov| and s (n x Ou) / |Ou x Ov| (s: the uv map's orientation
// against n, so mirrored uv bump outwards too). A slope (Bu, Bv) moves the normal by Bu termU - Bv termV.
// Used by the vertex shader for bump mapping and by the evaluation shader for displaced geometry.
#ifndef TEXGRAPH_BUMP_TERMS_GLSL
#define TEXGRAPH_BUMP_TERMS_GLSL

void bumpGeometryTerms(vec3 n, vec3 du, vec3 dv, out vec3 termU, out vec3 termV) {
    vec3 area = cross(du, dv);
    float a2 = dot(area, area), lu = dot(du, du), lv = dot(dv, dv);
    // No terms where the parameterization is singular: derivatives 1e4 times apart (a sphere's pole, where
    // 1/|Ou| grows without bound) or nearly parallel.
    bool sound = a2 > 1e-30 && a2 < 1e30 && a2 > 1e-8 * lu * lv && min(lu, lv) > 1e-8 * max(lu, lv);
    float inverseArea = sound ? inversesqrt(a2) : 0.0;
    if (dot(area, n) < 0.0) inverseArea = -inverseArea;
    termU = cross(n, dv) * inverseArea;
    termV = cross(n, du) * inverseArea;
}

#endif
