#version 460
// The probes' irradiance at the surfaces gi_surface.frag found, once per
// texel of the reduced resolution: the indirect light is smooth, so the
// forward pass interpolates it (indirect_upsample.glsl) instead of evaluating
// eight probes at every pixel. Each texel also keeps its surface's plane, so
// that the interpolation takes only samples on the pixel's own surface.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "frame.glsl"
#include "octahedral.glsl"
#include "probe_layout.glsl"
#include "bvh.glsl"
#include "probes.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = BINDING_SURFACE_POSITION) uniform sampler2D surface_position;
layout(set = 0, binding = BINDING_SURFACE_NORMAL) uniform sampler2D surface_normal;
layout(set = 0, binding = BINDING_GATHERED_IRRADIANCE, rgba32f) uniform writeonly image2D gathered_irradiance;  // rgb; a: plane offset
layout(set = 0, binding = BINDING_GATHERED_PLANE, rgba32f) uniform writeonly image2D gathered_plane;       // xyz: normal; w: 1 if valid

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, imageSize(gathered_irradiance)))) return;
    vec4 p = texelFetch(surface_position, texel, 0);
    vec3 n = texelFetch(surface_normal, texel, 0).xyz;
    if (p.w == 0.0) {
        imageStore(gathered_irradiance, texel, vec4(0.0));
        imageStore(gathered_plane, texel, vec4(0.0));
        return;
    }
    float reach = viewer_distance(p.xyz);
    // As towards_viewer(), divided by the distance already taken.
    vec3 v = frame.camera_forward.w != 0.0 ? -frame.camera_forward.xyz : (frame.camera_position.xyz - p.xyz) / reach;
    vec3 e = probe_irradiance_at(p.xyz, n, v, reach);
    imageStore(gathered_irradiance, texel, vec4(e, dot(n, p.xyz)));
    imageStore(gathered_plane, texel, vec4(n, 1.0));
}
