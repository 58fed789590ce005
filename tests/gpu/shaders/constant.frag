#version 450
// Shades every fragment with the push-constant colour.
layout(push_constant) uniform Params {
    vec4 color;
    float depth;
} params;
layout(location = 0) out vec4 color;

void main() { color = params.color; }
