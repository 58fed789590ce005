#version 450
// One triangle that covers the whole viewport at a constant depth, so depth
// and colour passes rasterize every pixel without a vertex buffer.
layout(push_constant) uniform Params {
    vec4 color;
    float depth;
} params;

void main() {
    const vec2 corner = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(corner * 2.0 - 1.0, params.depth, 1.0);
}
