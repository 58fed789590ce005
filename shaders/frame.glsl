// The per-frame uniforms every pass of the frame reads (std140). The C++
// twin is engine/render/frame_uniforms.hpp; keep the two in the same order.
#define MAX_EMITTER_TRIANGLES 16
#define LIGHT_AREA 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2
#define LIGHT_DIRECTIONAL 3

layout(set = 0, binding = 0, std140) uniform Frame {
    mat4 camera_view_proj;
    mat4 light_view;       // world -> light view space (looks down -z)
    mat4 light_proj;       // light view -> clip (Vulkan, y down, depth 0..1)
    vec4 camera_position;  // xyz
    vec4 light_position;   // xyz; w: LIGHT_* type
    vec4 light_direction;  // xyz: where the light travels (area: the emitter's normal)
    vec4 light_color;      // area: radiance; point/spot: intensity (W/sr); directional: irradiance
    vec4 spot_cones;       // x: cos(outer), y: cos(inner)
    vec4 ambient;          // rgb: constant ambient irradiance
    vec4 shadow;           // x near, y far, z 1 if orthographic, w texel size at unit depth (or absolute)
    vec4 seed;             // x: hemisphere radius, y: sample count, z: shadow-map size
    ivec4 counts;          // x: emitter triangles
    vec4 emitter[3 * MAX_EMITTER_TRIANGLES];  // area light corners, CCW seen from the lit side
} frame;
