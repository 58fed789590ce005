#version 450
// The forward pass of the shadow frame: shades with the combined shadow map.
layout(push_constant) uniform Params {
    vec4 color;
    float depth;
} params;
layout(binding = 0) uniform sampler2D shadow;
layout(location = 0) out vec4 radiance;

void main() {
    const float s = texelFetch(shadow, ivec2(gl_FragCoord.xy), 0).r;
    radiance = vec4(s, 2.0 * s, params.depth, params.color.a);
}
