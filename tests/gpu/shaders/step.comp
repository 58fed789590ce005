#version 450
// One link of the aliasing chain: target = source * 2 + 1.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D source;
layout(binding = 1, r32f) writeonly uniform image2D target;

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    const ivec2 size = imageSize(target);
    if (p.x >= size.x || p.y >= size.y) return;
    imageStore(target, p, vec4(texelFetch(source, p, 0).r * 2.0 + 1.0));
}
