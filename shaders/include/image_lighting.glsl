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
// (n.v, roughness); `inverseIor` 1 / the dielectric's index of refraction (0: glTF's default 1.5).
vec3 metallicRoughnessRadiance(vec3 baseColor, float metallic, vec3 irradiance, vec3 prefiltered, vec2 albedo,
                               float inverseIor) {
    vec3 f0 = mix(vec3(dielectricF0(inverseIor)), baseColor, metallic);
    vec3 diffuseColor = mix(baseColor, vec3(0.0), metallic);
    vec3 singleScatter = f0 * albedo.x + albedo.y; // the split sum's second factor
    // What single scattering loses on rough surfaces (light bouncing between microfacets) comes back as
    // Fdez-Aguera's multiple-scattering term (as three.js and the Khronos sample viewer add it): the lost
    // fraction 1 - Ess, reflected again with the average Fresnel, lit by the irradiance. A white metal under
    // a uniform sky then reflects the sky whatever its roughness.
    float singleAlbedo = albedo.x + albedo.y;
    vec3 averageFresnel = f0 + (1.0 - f0) / 21.0;
    vec3 multiScatter = singleScatter * averageFresnel * (1.0 - singleAlbedo) /
                        (1.0 - (1.0 - singleAlbedo) * averageFresnel);
    vec3 radianceOfIrradiance = irradiance / 3.14159265358979;
    // The diffuse layer gets what neither specular term reflects (the (1 - F) of the specification's
    // dielectric mix, integrated), so a white dielectric under a uniform sky reflects exactly the sky.
    vec3 diffuse = diffuseColor * (1.0 - singleScatter - multiScatter) * radianceOfIrradiance;
    vec3 specular = prefiltered * singleScatter + multiScatter * radianceOfIrradiance;
    return diffuse + specular;
}

#endif
