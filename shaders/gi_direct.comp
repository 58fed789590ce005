#version 460
// The light that reaches each probe ray's hit straight from the lights
// (SHADOWS 1: through the frame's binary shadow test, 2: the soft technique's
// visibility), plus what the hit emits; the
// sky for rays that leave the scene. It does not change from one update to
// the next, so the frame computes it once. One workgroup per probe.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "frame.glsl"
#include "irradiance.glsl"
#if SHADOWS
#include "shadow_test.glsl"
#endif
#include "octahedral.glsl"
#include "probe_layout.glsl"
#include "gi_hits.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = BINDING_PROBE_DIRECT, std430) writeonly buffer Direct { vec4 direct[]; };

void main() {
    uint probe = gl_WorkGroupID.x;
    uint rays = probe_grid.counts.w;
    bool on = probe_data[probe].w != 0.0;
    for (uint ray = gl_LocalInvocationID.x; ray < rays; ray += gl_WorkGroupSize.x) {
        uint id = probe * rays + ray;
        Hit hit = hits[id];
        vec3 l = vec3(0.0);
        if (!on) {
            l = vec3(0.0);  // switched off: never read
        } else if (hit.position.w < 0.0) {
            l = probe_grid.sky.rgb;
        } else if (hit.normal.w != 0.0) {  // the back of a single-sided surface is black
            vec3 x = hit.position.xyz;
            vec3 n = hit.normal.xyz;
            vec3 e = vec3(0.0);
            for (int light = 0; light < frame.counts.x; ++light) {
                vec3 from_light = direct_irradiance(light, x, n);
#if SHADOWS == 1
                if (from_light != vec3(0.0)) from_light *= surface_visibility(light, x, n);
#elif SHADOWS == 2
                if (from_light != vec3(0.0)) from_light *= light_visibility(light, x, n);
#endif
                e += from_light;
            }
            l = hit.emission.rgb + hit.albedo.rgb / PI * e;
        }
        direct[id] = vec4(l, 1.0);
    }
}
