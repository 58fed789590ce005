#version 460
// The viewer's panel: vertex colour times the font atlas's coverage. The
// atlas is a storage buffer of 8-bit coverage (four texels a word), so it
// needs no image, layout or upload pass. On an sRGB swapchain, which encodes
// on write, ImGui's sRGB-encoded colours are decoded first.
layout(constant_id = 0) const bool target_is_srgb = false;
layout(set = 0, binding = 0, std430) readonly buffer Atlas {
    uint width;
    uint height;
    uint texels[];
} atlas;
layout(location = 0) in vec2 uv;
layout(location = 1) in vec4 color;
layout(location = 0) out vec4 out_color;

float coverage(vec2 at) {
    ivec2 size = ivec2(atlas.width, atlas.height);
    ivec2 texel = clamp(ivec2(at * vec2(size)), ivec2(0), size - 1);
    uint i = uint(texel.y * size.x + texel.x);
    return float((atlas.texels[i >> 2] >> (8u * (i & 3u))) & 0xffu) / 255.0;
}

vec3 srgb_decode(vec3 c) {
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

void main() {
    vec3 rgb = target_is_srgb ? srgb_decode(color.rgb) : color.rgb;
    out_color = vec4(rgb, color.a * coverage(uv));
}
