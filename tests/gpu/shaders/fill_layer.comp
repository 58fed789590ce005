#version 450
// Fills one layer (bound as a 2D view of it): image[x, y] = 1000 * layer + x + y * width,
// with the layer number in the push constants' depth.
layout(push_constant) uniform Params {
    vec4 color;
    float depth;
} params;
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, r32f) writeonly uniform image2D target;

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    const ivec2 size = imageSize(target);
    if (p.x >= size.x || p.y >= size.y) return;
    imageStore(target, p, vec4(1000.0 * params.depth + float(p.x + p.y * size.x)));
}
