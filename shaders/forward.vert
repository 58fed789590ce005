#version 460
// The forward pass's vertex stage: world-space vertices (transforms were
// applied when the scene was loaded) into the camera's clip space.
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 0) out vec3 world_position;
layout(location = 1) out vec3 world_normal;

void main() {
    world_position = position;
    world_normal = normal;
    gl_Position = frame.camera_view_proj * vec4(position, 1.0);
}
