#version 460
// The viewer's present pass: the frame's linear radiance onto the swapchain
// image, pixel for pixel (both have the window's size), through the display
// transform that PNG output uses (engine/image/display.cpp, the C++ twin of
// the curves below): exposure, then a tone curve. An *_SRGB swapchain
// encodes on write; for a UNORM one this shader encodes, with the transfer
// function the PNG writer uses (image::srgb_encode), so the window shows what
// `xilight render` writes.
layout(constant_id = 0) const bool encode_srgb = false;
layout(set = 0, binding = 0) uniform sampler2D radiance;
layout(push_constant) uniform Display {
    float scale;  // 2^exposure
    int curve;    // image::ToneCurve: 0 none, 1 khr-neutral, 2 aces
} display;
layout(location = 0) out vec4 color;

float srgb_encode(float linear) {
    float x = clamp(linear, 0.0, 1.0);
    return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}

// Khronos PBR Neutral, from its specification.
vec3 khr_neutral(vec3 c) {
    const float f90 = 0.04, ks = 0.8 - f90, kd = 0.15;
    float x = min(c.r, min(c.g, c.b));
    c -= x <= 2.0 * f90 ? x - x * x / (4.0 * f90) : f90;
    float peak = max(c.r, max(c.g, c.b));
    if (peak <= ks) return c;
    float compressed = 1.0 - (1.0 - ks) * (1.0 - ks) / (peak + 1.0 - 2.0 * ks);
    float g = 1.0 / (kd * (peak - compressed) + 1.0);
    return c * (compressed / peak) * g + vec3(compressed) * (1.0 - g);
}

// Narkowicz 2015's fit of the ACES filmic curve.
vec3 aces(vec3 c) { return clamp((c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0); }

void main() {
    vec3 c = texelFetch(radiance, ivec2(gl_FragCoord.xy), 0).rgb;
    c = mix(max(c, vec3(0.0)), vec3(0.0), isnan(c)) * display.scale;
    if (display.curve == 1) c = khr_neutral(c);
    else if (display.curve == 2) c = aces(c);
    if (encode_srgb) c = vec3(srgb_encode(c.r), srgb_encode(c.g), srgb_encode(c.b));
    color = vec4(c, 1.0);
}
