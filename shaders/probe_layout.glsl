// The probe grid's data as every GI shader sees it: probe positions and
// whether each is on (BINDING_PROBE_DATA), and where each probe's tile lies in
// the irradiance atlas (probe_atlas.glsl, which C++ shares). Needs frame.glsl
// and octahedral.glsl.
#include "bindings.glsl"
#include "probe_atlas.glsl"
#include "probe_grid.glsl"
layout(set = 0, binding = BINDING_PROBE_DATA, std430) readonly buffer ProbeData {
    vec4 probe_data[];  // xyz: position (relocated); w: 1 on, 0 off
};

// The atlas texel (top left of the tile is 0, 0 with its border) where probe `probe`'s tile starts.
ivec2 probe_tile_corner(uint probe, uint interior) {
    return ivec2(probe_tile_origin(probe, probe_grid.atlas.x, interior));
}

// Atlas coordinates (normalised) of direction d in probe `probe`'s tile.
vec2 probe_tile_uv(uint probe, vec3 d, uint interior, vec2 atlas_size) {
    vec2 texel = vec2(probe_tile_corner(probe, interior)) + 1.0 + (octahedral_encode(d) * 0.5 + 0.5) * float(interior);
    return texel / atlas_size;
}

uint probe_index(ivec3 cell) {
    uvec3 n = probe_grid.counts.xyz;
    return uint(cell.x) + n.x * (uint(cell.y) + n.y * uint(cell.z));
}
