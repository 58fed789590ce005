#version 460
// The surfaces the camera sees, at the indirect light's reduced resolution:
// world position and normal for gi_gather.comp (forward.vert feeds it).
layout(location = 0) in vec3 world_position;
layout(location = 1) in vec3 world_normal;
layout(location = 0) out vec4 position;  // xyz; w: 1 where a surface is
layout(location = 1) out vec4 normal;    // xyz, facing the camera

void main() {
    vec3 n = normalize(world_normal);
    if (!gl_FrontFacing) n = -n;  // only double-sided materials reach here from behind
    position = vec4(world_position, 1.0);
    normal = vec4(n, 0.0);
}
