#version 460
// Depth-only shadow passes: scene vertices into the light's clip space. The
// two passes differ only in which faces they cull.
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"

layout(location = 0) in vec3 position;
layout(push_constant) uniform Layer { uint layer; };  // of the shadow maps: a light's map, or a cube face

void main() {
    mat4 proj = frame.lights[int(frame.layer_eye[layer].w)].proj;
    gl_Position = proj * frame.light_views[layer] * vec4(position, 1.0);
}
