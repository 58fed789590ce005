#version 460
// One update of the probes, part 1: the radiance each probe ray brings back,
// its hit's direct light (gi_direct.comp) plus what the probes, as the last
// update left them, send to the hit: so every update adds a bounce. The eight
// probes around each hit and their weights are fixed (engine/gi/probe_weights.hpp),
// so an update only fetches their irradiance. One workgroup per probe.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "frame.glsl"
#include "octahedral.glsl"
#include "probe_layout.glsl"
#include "gi_hits.glsl"

const float PI = 3.14159265358979;

layout(local_size_x = 64) in;
layout(set = 0, binding = BINDING_PROBE_IRRADIANCE) uniform sampler2D probe_irradiance;
layout(set = 0, binding = BINDING_PROBE_RADIANCE, std430) writeonly buffer Radiance { vec4 radiance[]; };
layout(set = 0, binding = BINDING_PROBE_DIRECT, std430) readonly buffer Direct { vec4 direct[]; };
struct Weights {
    uvec4 probes_low, probes_high;
    vec4 weights_low, weights_high;
};
layout(set = 0, binding = BINDING_PROBE_HIT_WEIGHTS, std430) readonly buffer HitWeights { Weights hit_weights[]; };

void main() {
    uint probe = gl_WorkGroupID.x;
    uint rays = probe_grid.counts.w;
    uint interior = probe_grid.atlas.y;
    vec2 atlas_size = probe_grid.atlas_size.xy;
    for (uint ray = gl_LocalInvocationID.x; ray < rays; ray += gl_WorkGroupSize.x) {
        uint id = probe * rays + ray;
        Weights w = hit_weights[id];
        vec3 l = direct[id].rgb;
        float total = dot(w.weights_low, vec4(1.0)) + dot(w.weights_high, vec4(1.0));
        if (total > 0.0) {  // a hit some probe sees
            Hit hit = hits[id];
            // The hit's normal is the same direction in every probe's tile: encode it once.
            vec2 in_tile = 1.0 + (octahedral_encode(hit.normal.xyz) * 0.5 + 0.5) * float(interior);
            vec3 e = vec3(0.0);
            // All eight, weights of zero included: no divergence between invocations.
            for (int i = 0; i < 4; ++i) {
                vec2 low = (vec2(probe_tile_corner(w.probes_low[i], interior)) + in_tile) / atlas_size;
                vec2 high = (vec2(probe_tile_corner(w.probes_high[i], interior)) + in_tile) / atlas_size;
                e += w.weights_low[i] * textureLod(probe_irradiance, low, 0.0).rgb;
                e += w.weights_high[i] * textureLod(probe_irradiance, high, 0.0).rgb;
            }
            l += hit.albedo.rgb / PI * e;
        }
        radiance[id] = vec4(l, 1.0);
    }
}
