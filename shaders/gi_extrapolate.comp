#version 460
// After a still frame's last update: adds the tail the updates did not run,
// the last change times r / (1 - r) (gi_check.comp), to every texel of every
// probe's tile. One workgroup per probe, one invocation per tile texel.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "frame.glsl"
#include "octahedral.glsl"
#include "probe_layout.glsl"
#include "gi_status.glsl"

const uint N = 6u;  // interior texels per side: engine/render/probe_volume.hpp

layout(local_size_x = 8, local_size_y = 8) in;  // the tile, border included
layout(set = 0, binding = BINDING_PROBE_IRRADIANCE_OUT, rgba32f) uniform image2D irradiance_out;
layout(set = 0, binding = BINDING_PROBE_IRRADIANCE_CHANGE, rgba32f) uniform readonly image2D irradiance_change;

void main() {
    uint probe = gl_WorkGroupID.x;
    float scale = uintBitsToFloat(status.extrapolation);
    // The last update ran after the last check (the frame ran out of updates): its own ratio.
    float change = uintBitsToFloat(status.max_change), before = uintBitsToFloat(status.last_change);
    if (change > 0.0 && before > 0.0 && status.updates >= 3u) {
        float r = min(change / before, 0.9);
        scale = r / (1.0 - r);
    }
    if (probe_data[probe].w == 0.0 || scale == 0.0) return;
    ivec2 texel = probe_tile_corner(probe, N) + ivec2(gl_LocalInvocationID.xy);
    vec3 e = imageLoad(irradiance_out, texel).rgb + scale * imageLoad(irradiance_change, texel).rgb;
    imageStore(irradiance_out, texel, vec4(max(e, vec3(0.0)), 1.0));
}
