// Irradiance from the probe grid at a surface point (DDGI, Majercik et al.
// 2019): the eight probes of the point's cell, each weighted by trilinear
// position, by how much it faces the point's side, and by Chebyshev's bound
// on whether the point is visible from it given the probe's depth moments
// (which is what keeps light from leaking through walls). Needs frame.glsl,
// octahedral.glsl and probe_layout.glsl.
layout(set = 0, binding = 4) uniform sampler2D probe_irradiance;  // rgb irradiance, tiles with borders
layout(set = 0, binding = 5) uniform sampler2D probe_depth;       // rg: mean and mean square of distance

// p: the point, n: its normal, v: unit direction from it towards its viewer
// (the camera, or the probe whose ray found it).
vec3 probe_irradiance_at(vec3 p, vec3 n, vec3 v) {
    vec3 spacing = frame.probe_spacing.xyz;
    // Off the surface, mostly towards the viewer, so the point does not shadow itself.
    vec3 biased = p + (0.2 * n + 0.8 * v) * frame.probe_spacing.w;
    vec3 grid = (biased - frame.probe_origin.xyz) / spacing;
    ivec3 last = ivec3(frame.probe_counts.xyz) - 1;
    ivec3 base = clamp(ivec3(floor(grid)), ivec3(0), max(last - 1, ivec3(0)));
    vec3 alpha = clamp(grid - vec3(base), 0.0, 1.0);
    vec3 sum = vec3(0.0);
    float total = 0.0;
    for (int i = 0; i < 8; ++i) {
        ivec3 offset = ivec3(i & 1, (i >> 1) & 1, (i >> 2) & 1);
        uint index = probe_index(min(base + offset, last));
        vec4 probe = probe_data[index];
        if (probe.w == 0.0) continue;
        // A probe behind the surface sees its other side: weigh it down, never to zero.
        vec3 to_probe = normalize(probe.xyz - p);
        float wrap = (dot(to_probe, n) + 1.0) * 0.5;
        float weight = wrap * wrap + 0.2;
        // Chebyshev: how likely the point is to be no farther than what the probe sees that way.
        vec3 from_probe = biased - probe.xyz;
        float distance = length(from_probe);
        vec2 moments = textureLod(probe_depth, probe_tile_uv(index, from_probe / max(distance, 1e-30), frame.probe_atlas.z,
                                                             frame.probe_atlas_size.zw), 0.0).rg;
        if (distance > moments.x) {
            float variance = abs(moments.y - moments.x * moments.x);
            float excess = distance - moments.x;
            float visible = variance / (variance + excess * excess);
            weight *= max(visible * visible * visible, 0.05);
        }
        weight = max(weight, 1e-6);
        // Small weights fade out faster than linearly, which removes most of the remaining leaks.
        const float crush = 0.2;
        if (weight < crush) weight *= weight * weight / (crush * crush);
        vec3 trilinear = mix(1.0 - alpha, alpha, vec3(offset));
        weight *= trilinear.x * trilinear.y * trilinear.z;
        vec3 irradiance = textureLod(probe_irradiance, probe_tile_uv(index, n, frame.probe_atlas.y,
                                                                     frame.probe_atlas_size.xy), 0.0).rgb;
        sum += weight * irradiance;
        total += weight;
    }
    return total > 0.0 ? sum / total : vec3(0.0);
}
