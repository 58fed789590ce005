#version 450
// The start of the aliasing chain: image[x, y] = x + y * width.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, r32f) writeonly uniform image2D target;

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    const ivec2 size = imageSize(target);
    if (p.x >= size.x || p.y >= size.y) return;
    imageStore(target, p, vec4(float(p.x + p.y * size.x)));
}
