#version 460
// The viewer's present pass: the frame's linear radiance onto the swapchain
// image, pixel for pixel (both have the window's size). An *_SRGB swapchain
// encodes on write; for a UNORM one this shader encodes, with the transfer
// function the PNG writer uses (image::srgb_encode), so the window shows what
// `xilight render` writes.
layout(constant_id = 0) const bool encode_srgb = false;
layout(set = 0, binding = 0) uniform sampler2D radiance;
layout(location = 0) out vec4 color;

float srgb_encode(float linear) {
    float x = clamp(linear, 0.0, 1.0);
    return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}

void main() {
    vec3 c = texelFetch(radiance, ivec2(gl_FragCoord.xy), 0).rgb;
    if (encode_srgb) c = vec3(srgb_encode(c.r), srgb_encode(c.g), srgb_encode(c.b));
    color = vec4(c, 1.0);
}
