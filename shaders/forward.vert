#version 460
// The forward pass's vertex stage: world-space vertices (transforms were
// applied when the scene was loaded) into the camera's clip space.
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv0;
layout(location = 3) in vec2 uv1;
layout(location = 4) in vec4 color;
layout(location = 5) in vec4 tangent;
// Centroid: with multisampling, a pixel that an edge crosses is shaded where
// the primitive covers it, not at the pixel's centre beyond the primitive's
// edge (there a floor's position lies inside the wall, in the sun).
// The position goes with a fourth coordinate, 1 at every vertex, and is
// divided by it in the fragment stage: lavapipe (Mesa 22.3) divides a
// perspective-correct centroid input by the 1 / w of another point, which put
// edge pixels up to a pixel outside their primitive (lit lines along every
// seam at 4x MSAA); the constant comes out with the same error, which cancels.
layout(location = 0) centroid out vec4 world_position;
layout(location = 1) centroid out vec3 world_normal;
layout(location = 2) centroid out vec2 world_uv0;
layout(location = 3) centroid out vec2 world_uv1;
layout(location = 4) centroid out vec4 vertex_color;
layout(location = 5) centroid out vec4 world_tangent;

void main() {
    world_position = vec4(position, 1.0);
    world_normal = normal;
    world_uv0 = uv0;
    world_uv1 = uv1;
    vertex_color = color;
    world_tangent = tangent;
    gl_Position = frame.camera_view_proj * vec4(position, 1.0);
}
