#version 460
// The viewer's panel: Dear ImGui's triangles, in window pixels, to clip space.
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 color;  // R8G8B8A8_UNORM, sRGB-encoded as ImGui chooses colours
layout(push_constant) uniform Transform {
    vec2 scale;   // 2 / window size
    vec2 offset;  // -1, -1
} transform;
layout(location = 0) out vec2 out_uv;
layout(location = 1) out vec4 out_color;

void main() {
    out_uv = uv;
    out_color = color;
    gl_Position = vec4(position * transform.scale + transform.offset, 0.0, 1.0);
}
