#version 450
// Adds each texel's coordinates to what the image already holds:
// image[p] += (x, y, 0, 1). The result depends on the previous contents.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba32f) uniform image2D target;

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= imageSize(target).x || p.y >= imageSize(target).y) return;
    imageStore(target, p, imageLoad(target, p) + vec4(p, 0.0, 1.0));
}
