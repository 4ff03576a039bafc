// The glTF metallic-roughness BRDF (the specification's appendix B) lit by an environment, as
// image_lighting.hpp prepares it: spherical-harmonic irradiance for the diffuse layer, the prefiltered cube
// and the directional-albedo table for the specular one, Fdez-Aguera's multiple scattering for what single
// scattering loses. The one GLSL form of it: the glTF viewer's shader and techniques' METALLIC_ROUGHNESS
// combine function both call these; image_lighting.cpp's metallicRoughnessRadiance is the double-precision
// twin that the tests hold them to. Directions are in the map frame (+z up). Needs no interface block.
#ifndef TEXGRAPH_IMAGE_LIGHTING_GLSL
#define TEXGRAPH_IMAGE_LIGHTING_GLSL

// E(d) = sum c_i Y_i(d): the cosine-convolved coefficients at a unit direction, never below zero
// (band-limited ringing dips below it behind bright sources).
vec3 irradianceAt(vec4 coefficients[9], vec3 d) {
    float basis[9] = float[9](0.282095, 0.488603 * d.y, 0.488603 * d.z, 0.488603 * d.x, 1.092548 * d.x * d.y,
                              1.092548 * d.y * d.z, 0.315392 * (3.0 * d.z * d.z - 1.0), 1.092548 * d.x * d.z,
                              0.546274 * (d.x * d.x - d.y * d.y));
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 9; ++i) sum += coefficients[i].rgb * basis[i];
    return max(sum, vec3(0.0));
}

// The albedo table's column: n.v kept off zero, where grazing views would divide by it.
float imageLightingNDotV(vec3 n, vec3 toEye) {
    return clamp(dot(n, toEye), 1e-4, 1.0);
}

// A dielectric's F0 from 1 / its index of refraction (KHR_materials_ior): ((ior - 1) / (ior + 1))^2, that is
// ((1 - r) / (1 + r))^2; 0 stands for glTF's default 1.5, whose F0 is 0.04.
float dielectricF0(float inverseIor) {
    if (inverseIor <= 0.0) return 0.04;
    float q = (1.0 - inverseIor) / (1.0 + inverseIor);
    return q * q;
}

// The radiance towards the eye, from what the lookups gave: `irradiance` E(n), `prefiltered` the cube at the
// reflected direction and level roughness x (levels - 1), `albedo` the table's (scale, bias) at
// (n.v, roughness); the dielectric's Fresnel as `dielectricF0` and the specular weight w (F0 w, F90 w, before
// the metal mix: KHR_materials_specular and _ior); `diffuseRadiance` the light of the diffuse lobe (E / pi,
// or what a thin transmissive surface lets through).
vec3 surfaceRadiance(vec3 baseColor, float metallic, vec3 dielectricF0, float specularWeight, vec3 irradiance,
                     vec3 diffuseRadiance, vec3 prefiltered, vec2 albedo) {
    vec3 f0 = mix(specularWeight * dielectricF0, baseColor, metallic);
    float f90 = specularWeight + (1.0 - specularWeight) * metallic; // exactly 1 at w = 1
    vec3 diffuseColor = mix(baseColor, vec3(0.0), metallic);
    vec3 singleScatter = f0 * albedo.x + f90 * albedo.y; // the split sum's second factor
    // What single scattering loses on rough surfaces (light bouncing between microfacets) comes back as
    // Fdez-Aguera's multiple-scattering term (as three.js and the Khronos sample viewer add it): the lost
    // fraction 1 - Ess, reflected again with the average Fresnel, lit by the irradiance. A white metal under
    // a uniform sky then reflects the sky whatever its roughness.
    float singleAlbedo = albedo.x + albedo.y;
    vec3 averageFresnel = f0 + (f90 - f0) / 21.0;
    vec3 multiScatter = singleScatter * averageFresnel * (1.0 - singleAlbedo) /
                        (1.0 - (1.0 - singleAlbedo) * averageFresnel);
    // The diffuse layer gets what neither specular term reflects (the (1 - F) of the specification's
    // dielectric mix, integrated), so a white dielectric under a uniform sky reflects exactly the sky.
    vec3 diffuse = diffuseColor * (1.0 - singleScatter - multiScatter) * diffuseRadiance;
    vec3 specular = prefiltered * singleScatter + multiScatter * irradiance / 3.14159265358979;
    return diffuse + specular;
}

// The glTF material without extensions: F0 from 1 / its index of refraction, weight 1, lit by E / pi.
vec3 metallicRoughnessRadiance(vec3 baseColor, float metallic, vec3 irradiance, vec3 prefiltered, vec2 albedo,
                               float inverseIor) {
    return surfaceRadiance(baseColor, metallic, vec3(dielectricF0(inverseIor)), 1.0, irradiance,
                           irradiance / 3.14159265358979, prefiltered, albedo);
}

// KHR_materials_sheen's and _clearcoat's roughness bounds and the sheen's fits, as three.js shades them
// (image_lighting.cpp has the twins): Estevez and Kulla's fit of the Charlie sheen's directional albedo.
float sheenRoughness(float roughness) {
    return clamp(roughness, 0.07, 1.0);
}
float clearcoatRoughness(float roughness) {
    return clamp(roughness, 0.0525, 1.0);
}
float sheenEnvironmentBrdf(float nDotV, float roughness) {
    float r = sheenRoughness(roughness);
    float r2 = r * r;
    float a = r < 0.25 ? -339.2 * r2 + 161.4 * r - 25.9 : -8.48 * r2 + 14.3 * r - 9.95;
    float b = r < 0.25 ? 44.0 * r2 - 23.7 * r + 3.26 : 1.97 * r2 - 3.27 * r + 0.72;
    float dg = exp(a * clamp(nDotV, 0.0, 1.0) + b) + (r < 0.25 ? 0.0 : 0.1 * (r - 0.25));
    return clamp(dg / 3.14159265358979, 0.0, 1.0);
}
float sheenAlbedoScaling(vec3 color) {
    return 1.0 - 0.157 * max(color.r, max(color.g, color.b));
}
float charlieDistribution(float nDotH, float roughness) {
    float alpha = sheenRoughness(roughness) * sheenRoughness(roughness);
    float inverseAlpha = 1.0 / alpha;
    float sin2h = max(1.0 - nDotH * nDotH, 0.0078125);
    return (2.0 + inverseAlpha) * pow(sin2h, inverseAlpha * 0.5) / (2.0 * 3.14159265358979);
}
float neubeltVisibility(float nDotL, float nDotV) {
    return clamp(1.0 / (4.0 * (nDotL + nDotV - nDotL * nDotV)), 0.0, 1.0);
}

#endif
