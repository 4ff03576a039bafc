// Blinn-Phong lighting of one directional light plus ambient: the "primary colour" that textures modulate.
#ifndef TEXGRAPH_LIGHTING_GLSL
#define TEXGRAPH_LIGHTING_GLSL

struct LightingTerms {
    vec3 diffuse;  // multiplied by the surface colour
    vec3 specular; // added on top
};

// The two factors of Blinn-Phong: x the Lambert term max(n . l, 0), y the highlight (n . h)^shininess.
vec2 blinnPhongFactors(vec3 normal, vec3 toEye, vec3 toLight, float shininess) {
    float lambert = max(dot(normal, toLight), 0.0);
    vec3 halfway = normalize(toLight + toEye);
    // No highlight on the unlit side: a grazing light would otherwise leak a specular rim.
    float highlight = lambert > 0.0 ? pow(max(dot(normal, halfway), 0.0), shininess) : 0.0;
    return vec2(lambert, highlight);
}

LightingTerms blinnPhong(vec3 normal, vec3 toEye, vec3 toLight, vec3 lightColor, vec3 ambient, float specularStrength,
                         float shininess) {
    vec2 factors = blinnPhongFactors(normal, toEye, toLight, shininess);
    float lambert = factors.x, highlight = factors.y;
    LightingTerms terms;
    terms.diffuse = ambient + lightColor * lambert;
    terms.specular = lightColor * specularStrength * highlight;
    return terms;
}

#endif
