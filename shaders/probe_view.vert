#version 460
// The viewer's view of the probes: each probe a small sphere, drawn as a
// billboard facing the camera (six vertices, one instance per probe).
// Switched-off probes are smaller. No vertex buffer.
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "octahedral.glsl"
#include "probe_layout.glsl"

layout(location = 0) out vec2 corner;          // -1..1 across the billboard
layout(location = 1) flat out uint probe;
layout(location = 2) flat out vec3 right_axis;  // world-space billboard axes
layout(location = 3) flat out vec3 up_axis;
layout(location = 4) flat out vec3 towards_camera;
layout(location = 5) flat out float probe_on;

void main() {
    const vec2 corners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
    probe = gl_InstanceIndex;
    vec4 data = probe_data[probe];
    probe_on = data.w;
    vec3 spacing = probe_grid.spacing.xyz;
    float radius = (data.w != 0.0 ? 0.12 : 0.05) * min(spacing.x, min(spacing.y, spacing.z));
    towards_camera = towards_viewer(data.xyz);
    vec3 side = abs(towards_camera.y) < 0.99 ? vec3(0, 1, 0) : vec3(1, 0, 0);
    right_axis = normalize(cross(side, towards_camera));
    up_axis = cross(towards_camera, right_axis);
    corner = corners[gl_VertexIndex];
    // The billboard in front of the sphere's centre, so that the depth test sees the sphere's near side.
    vec3 world = data.xyz + radius * (corner.x * right_axis + corner.y * up_axis + towards_camera);
    gl_Position = frame.camera_view_proj * vec4(world, 1.0);
}
