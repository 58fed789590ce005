#version 460
// Depth-only shadow passes: scene vertices into the light's clip space. The
// two passes differ only in which faces they cull. MASKED 1: for alphaMode
// MASK materials, with what shadow_mask.frag needs to cut their holes.
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"

layout(location = 0) in vec3 position;
layout(push_constant) uniform Layer { uint layer; };  // of the shadow maps: a light's map, or a cube face
#if MASKED
layout(location = 2) in vec2 uv0;
layout(location = 3) in vec2 uv1;
layout(location = 4) in vec4 color;
layout(location = 0) out vec2 mask_uv0;
layout(location = 1) out vec2 mask_uv1;
layout(location = 2) out float mask_alpha;
#endif

void main() {
    mat4 proj = frame.lights[int(frame.layer_eye[layer].w)].proj;
    gl_Position = proj * frame.light_views[layer] * vec4(position, 1.0);
#if MASKED
    mask_uv0 = uv0;
    mask_uv1 = uv1;
    mask_alpha = color.a;
#endif
}
