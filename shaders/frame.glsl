// The per-frame uniforms every pass of the frame reads: frame_block.glsl's
// members as the uniform block `frame` (C++: engine/render/frame_uniforms.hpp).
#include "bindings.glsl"
#define FRAME_BLOCK_BEGIN layout(set = 0, binding = BINDING_FRAME, std140) uniform Frame {
#define FRAME_BLOCK_END } frame;
#include "frame_block.glsl"

// The unit direction from `p` towards the viewer: to the camera, or against
// an orthographic camera's view direction.
vec3 towards_viewer(vec3 p) {
    return frame.camera_forward.w != 0.0 ? -frame.camera_forward.xyz : normalize(frame.camera_position.xyz - p);
}

// How far the viewer is from `p`: to the camera, or along an orthographic camera's view direction.
float viewer_distance(vec3 p) {
    return frame.camera_forward.w != 0.0 ? dot(p - frame.camera_position.xyz, frame.camera_forward.xyz)
                                         : length(frame.camera_position.xyz - p);
}
