// The per-frame uniforms every pass of the frame reads (std140; the probes'
// have their own block, probe_block.glsl), written once
// for GLSL and C++: shaders/frame.glsl wraps the members in the uniform block
// `frame`, engine/render/frame_uniforms.hpp in the struct FrameUniforms (with
// GLM's types), each defining FRAME_BLOCK_BEGIN and FRAME_BLOCK_END first.
// Every member is a vec4, ivec4, uvec4 or mat4, or an array of them or of
// Light, so std140 and C++ lay them out alike (frame_uniforms.hpp checks the
// size, tests/unit/render/test_uniform_layout.cpp every member's offset).
// Keep to what both languages read: #defines, structs, members.
#ifndef XILIGHT_FRAME_BLOCK_GLSL
#define XILIGHT_FRAME_BLOCK_GLSL
#define MAX_LIGHTS 8              // lights beyond are left out with a note
#define MAX_SHADOW_LAYERS 96      // all lights' shadow-map layers together
#define MAX_EMITTER_TRIANGLES 64  // all area lights' triangles together
#define LIGHT_AREA 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2
#define LIGHT_DIRECTIONAL 3

struct Light {
    mat4 proj;         // view -> clip (Vulkan, y down, reversed depth 1..0) of each of its shadow-map layers
    vec4 position;     // xyz; w: LIGHT_* type
    vec4 direction;    // xyz: where the light travels (area: the emitter's normal)
    vec4 color;        // area: radiance; point/spot: intensity (W/sr); directional: irradiance
    vec4 cones;        // spot: x cos(outer), y cos(inner); z: the light's radius (area: of a disc of its area)
    vec4 shadow;       // x near, y far, z 1 if orthographic, w texel size at unit depth (or absolute), in view units
    ivec4 layers;      // x: its first shadow-map layer; y: layers per eye (1, 5 or 6 cube faces, or the cascades);
                       // z: texels per side; w: eyes (1, or points over an area light: soft)
    ivec4 emitter;     // area: x its first triangle in Frame.emitter, y how many
};

FRAME_BLOCK_BEGIN
    mat4 camera_view_proj;
    mat4 light_views[MAX_SHADOW_LAYERS];  // world -> view space (looks down -z) of each shadow-map layer (light_view.hpp; a cascade's is zoomed across)
    vec4 layer_eye[MAX_SHADOW_LAYERS];     // xyz: where each layer looks from; w: its light
    vec4 camera_position;  // xyz
    vec4 camera_forward;   // xyz: the view direction; w: 1 orthographic (every view ray parallel to it), 0 perspective
    vec4 ambient;          // rgb: constant ambient irradiance
    vec4 seed;             // x: hemisphere radius, y: sample count; z: pcf's kernel, texels across
    ivec4 counts;          // x: lights
    Light lights[MAX_LIGHTS];
    vec4 emitter[3 * MAX_EMITTER_TRIANGLES];  // area lights' corners, CCW seen from the lit side
FRAME_BLOCK_END

#endif
