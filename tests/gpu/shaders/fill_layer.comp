#version 450
// Fills one layer (bound as a 2D view of it):
//   image[x, y] = 1000 * depth + color.x + x + y * width
// with the push constants' depth (the layer number) and color.x (0, or a frame number).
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
    imageStore(target, p, vec4(1000.0 * params.depth + params.color.x + float(p.x + p.y * size.x)));
}
