#version 450
// The combine pass of the shadow frame: shadow = back + 4 * front, from the
// two depth maps (sampled as plain depth values).
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D back_faces;
layout(binding = 1) uniform sampler2D front_faces;
layout(binding = 2, r32f) writeonly uniform image2D shadow;

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= imageSize(shadow).x || p.y >= imageSize(shadow).y) return;
    const float back = texelFetch(back_faces, p, 0).r;
    const float front = texelFetch(front_faces, p, 0).r;
    imageStore(shadow, p, vec4(back + 4.0 * front));
}
