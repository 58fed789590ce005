#version 450
// Reads every texel of a sampled image and stores it, tagged with its index
// in .a, into a buffer: values[i] = texel + (0, 0, 0, i).
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D source;
layout(binding = 1) writeonly buffer Values { vec4 values[]; };

void main() {
    const ivec2 size = textureSize(source, 0);
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= size.x || p.y >= size.y) return;
    const int i = p.x + p.y * size.x;
    values[i] = texelFetch(source, p, 0) + vec4(0.0, 0.0, 0.0, float(i));
}
