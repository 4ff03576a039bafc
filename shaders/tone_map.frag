#version 450
// The tone curve (TONE_MAPPER, tone_map.glsl) from the scene's float target to the picture, pixel for pixel:
// the scene was drawn at its exposure with unbounded values; alpha is passed on.
#include "include/tone_map.glsl"

layout(set = 0, binding = 0) uniform sampler2D scene;
layout(location = 0) out vec4 outColor;

void main() {
    vec4 linear = texelFetch(scene, ivec2(gl_FragCoord.xy), 0);
    outColor = vec4(toneMap(linear.rgb), clamp(linear.a, 0.0, 1.0));
}
