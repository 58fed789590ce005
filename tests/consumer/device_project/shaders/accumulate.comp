#version 450
// Temporal accumulation: result = mix(previous frame's result, this frame's sample, 0.5),
// with the sample in the push constants' value.
layout(push_constant) uniform Params {
    vec4 color;
    float value;
} params;
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D history;
layout(binding = 1, r32f) writeonly uniform image2D result;

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= imageSize(result).x || p.y >= imageSize(result).y) return;
    imageStore(result, p, vec4(mix(texelFetch(history, p, 0).r, params.value, 0.5)));
}
