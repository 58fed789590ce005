#version 460
// One update of the probes, part 2: each probe's irradiance tile from its
// rays' radiance, E(n) = pi * sum(L cos) / sum(cos) over the rays in n's
// hemisphere (exact for uniform radiance), with the fixed weights of
// engine/gi/probe_blend.hpp. One workgroup per probe, one
// invocation per interior texel, which also writes the border texels that
// repeat it across the octahedral fold (so bilinear filtering is seamless,
// and no invocation waits for another). Also measures how much the update
// changed, for gi_check.comp. KEEP_CHANGE: keeps each texel's change for
// gi_extrapolate.comp (a still frame).
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "frame.glsl"
#include "octahedral.glsl"
#include "probe_layout.glsl"
#include "gi_status.glsl"

const uint N = 6u;  // interior texels per side: engine/render/probe_volume.hpp

layout(local_size_x = 6, local_size_y = 6) in;  // N x N
layout(set = 0, binding = BINDING_PROBE_RADIANCE, std430) readonly buffer Radiance { vec4 radiance[]; };
layout(set = 0, binding = BINDING_PROBE_IRRADIANCE_OUT, rgba32f) uniform image2D irradiance_out;
// Texel t's rays and weights at [t * rays, (t + 1) * rays), ended by END (engine/gi/probe_blend.hpp).
layout(set = 0, binding = BINDING_PROBE_BLEND_TERMS, std430) readonly buffer BlendTerms { uvec2 terms[]; };  // ray, float bits of its weight
const uint END = 0xffffffffu;
#if KEEP_CHANGE
layout(set = 0, binding = BINDING_PROBE_IRRADIANCE_CHANGE, rgba32f) uniform writeonly image2D irradiance_change;  // e - before, for gi_extrapolate.comp
#endif

// Writes e at interior texel (x, y) of the tile at `corner` (1..N, border
// included in the numbering) and at the border texels that repeat it: the
// inverse of gi::border_source (engine/gi/octahedral.cpp).
void store_texel(ivec2 at, vec3 e, vec3 change) {
    imageStore(irradiance_out, at, vec4(e, 1.0));
#if KEEP_CHANGE
    imageStore(irradiance_change, at, vec4(change, 0.0));
#endif
}

void store(ivec2 corner, uint x, uint y, vec3 e, vec3 change) {
    uint last = N + 1u;
    store_texel(corner + ivec2(x, y), e, change);
    if (y == 1u) store_texel(corner + ivec2(last - x, 0u), e, change);
    if (y == N) store_texel(corner + ivec2(last - x, last), e, change);
    if (x == 1u) store_texel(corner + ivec2(0u, last - y), e, change);
    if (x == N) store_texel(corner + ivec2(last, last - y), e, change);
    if (x == N && y == N) store_texel(corner, e, change);
    if (x == 1u && y == N) store_texel(corner + ivec2(last, 0u), e, change);
    if (x == N && y == 1u) store_texel(corner + ivec2(0u, last), e, change);
    if (x == 1u && y == 1u) store_texel(corner + ivec2(last, last), e, change);
}

void main() {
    uint probe = gl_WorkGroupID.x;
    if (probe_data[probe].w == 0.0) return;
    uvec2 t = gl_LocalInvocationID.xy;
    uint rays = probe_grid.counts.w;
    uint first = probe * rays;
    uint list = (t.y * N + t.x) * rays;
    vec3 e = vec3(0.0);
    for (uint j = 0u; j < rays; ++j) {
        uvec2 term = terms[list + j];
        if (term.x == END) break;
        e += uintBitsToFloat(term.y) * radiance[first + term.x].rgb;
    }
    ivec2 corner = probe_tile_corner(probe, N);
    vec3 before = imageLoad(irradiance_out, corner + 1 + ivec2(t)).rgb;
    store(corner, t.x + 1u, t.y + 1u, e, e - before);
    // Relative change, against a floor of a thousandth of the last update's brightest texel.
    float brightest = max(e.r, max(e.g, e.b));
    float scale = max(brightest, max(1e-3 * uintBitsToFloat(status.previous_max), 1e-30));
    vec3 delta = abs(e - before);
    atomicMax(status.max_change, floatBitsToUint(max(delta.r, max(delta.g, delta.b)) / scale));
    atomicMax(status.max_value, floatBitsToUint(brightest));
}
