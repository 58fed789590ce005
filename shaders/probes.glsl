// Irradiance from the probe grid at a surface point: the eight probes of the
// point's cell, each weighted by trilinear position and by how much it faces
// the point's side (DDGI, Majercik et al. 2019), but only those the point
// sees, tested by a segment against the scene (which is what keeps light from
// leaking through walls, however thin); where those carry little of the
// cell's weight, faded into the visible probes of the ring of cells around
// it, and only where those fail too into all eight. The C++ twin is
// engine/gi/probe_weights.cpp. Needs frame.glsl, octahedral.glsl,
// probe_layout.glsl and bvh.glsl.
#include "bindings.glsl"
#include "probe_grid.glsl"
layout(set = 0, binding = BINDING_PROBE_IRRADIANCE) uniform sampler2D probe_irradiance;  // rgb irradiance, tiles with borders

// How much the visible probes' normalised sum counts, against the fallback's,
// when they carry `share` of the weight of all active probes (gi/probe_weights.hpp says why).
float probe_visible_share(float share) { return share >= 0.25 ? 1.0 : share / 0.25; }

struct ProbeSums {
    vec3 all, seen;  // weighted irradiance of every active probe, of the visible ones
    float all_weight, seen_weight;
};

// The probes of the block of `width` (2: the cell; 4: the cell and the ring
// around it) around grid coordinates `grid`, weighted by a tent `width / 2`
// cells wide on each axis, seen from `from` (in the cell `base`).
ProbeSums probe_sums(vec3 from, vec3 grid, ivec3 base, int width, vec3 p, vec3 n) {
    ivec3 last = ivec3(probe_grid.counts.xyz) - 1;
    // A segment in the cell stays in it: its own triangles decide (gi/cell_bvhs.hpp); others cross cells.
    uvec3 cells = uvec3(max(last, ivec3(1)));
    uint tree = width == 2 ? uint(base.x) + cells.x * (uint(base.y) + cells.y * uint(base.z)) : bvh_scene_tree();
    float reach = float(width) * 0.5;
    ProbeSums s = ProbeSums(vec3(0.0), vec3(0.0), 0.0, 0.0);
    int first = 1 - width / 2;
    for (int i = 0; i < width * width * width; ++i) {
        ivec3 cell = base + first + ivec3(i % width, (i / width) % width, i / (width * width));
        if (any(lessThan(cell, ivec3(0))) || any(greaterThan(cell, last))) continue;
        vec3 tent = max(1.0 - abs(grid - vec3(cell)) / reach, 0.0);
        float weight = tent.x * tent.y * tent.z;
        uint index = probe_index(cell);
        vec4 probe = probe_data[index];
        if (probe.w == 0.0 || weight == 0.0) continue;
        // A probe behind the surface sees its other side: weigh it down, never to zero.
        float wrap = (dot(normalize(probe.xyz - p), n) + 1.0) * 0.5;
        weight *= wrap * wrap + 0.2;
        vec3 irradiance = textureLod(probe_irradiance, probe_tile_uv(index, n, probe_grid.atlas.y,
                                                                     probe_grid.atlas_size.xy), 0.0).rgb;
        s.all += weight * irradiance;
        s.all_weight += weight;
        if (!segment_blocked(tree, from, probe.xyz)) {
            s.seen += weight * irradiance;
            s.seen_weight += weight;
        }
    }
    return s;
}

// p: the point, n: its normal, v: unit direction from it towards its viewer
// (the camera), `reach` how far away the viewer is.
vec3 probe_irradiance_at(vec3 p, vec3 n, vec3 v, float reach) {
    // Off the surface, mostly towards the viewer, along a path the viewer sees
    // (so never through a wall), so that the point does not hide itself.
    vec3 from = p + (0.2 * n + 0.8 * v) * min(probe_grid.spacing.w, 0.5 * reach);
    vec3 grid = (from - probe_grid.origin.xyz) / probe_grid.spacing.xyz;
    ivec3 last = ivec3(probe_grid.counts.xyz) - 1;
    ivec3 base = clamp(ivec3(floor(grid)), ivec3(0), max(last - 1, ivec3(0)));
    grid = clamp(grid, vec3(0.0), vec3(last));
    ProbeSums cell = probe_sums(from, grid, base, 2, p, n);
    if (!(cell.all_weight > 0.0)) return vec3(0.0);
    float trust = probe_visible_share(cell.seen_weight / cell.all_weight);
    vec3 e = trust > 0.0 ? trust * cell.seen / cell.seen_weight : vec3(0.0);
    if (trust < 1.0) {
        // Too little of the cell is in sight: the ring around it, and only then all of the cell.
        ProbeSums ring = probe_sums(from, grid, base, 4, p, n);
        float ring_trust = ring.all_weight > 0.0 ? probe_visible_share(ring.seen_weight / ring.all_weight) : 0.0;
        vec3 fallback = (ring_trust > 0.0 ? ring_trust * ring.seen / ring.seen_weight : vec3(0.0)) +
                        (1.0 - ring_trust) * cell.all / cell.all_weight;
        e += (1.0 - trust) * fallback;
    }
    return e;
}
