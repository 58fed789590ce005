#version 460
// Before each update of the probes: is the light converged? The updates
// change the probes by a geometric sequence (each bounce brings back a
// fraction of the last), so the error left after update k is about the
// tail change_k * r / (1 - r), r the ratio of successive changes. A still
// frame adds that tail at the end (gi_extrapolate.comp), so it may stop when
// the error of that estimate, change_k * |r_k - r_k-1| / (1 - r)^2, is below
// the tolerance; the viewer, which does not extrapolate, when the tail itself
// is. The answer sizes the next relight and blend dispatches (indirect), so
// that a converged grid costs nothing. EXTRAPOLATE: a still frame's rule.
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "probe_grid.glsl"
#include "gi_status.glsl"

layout(local_size_x = 1) in;

const float MAX_RATIO = 0.9;  // slower than this, the tail is too uncertain to add

void main() {
    bool updated = status.relight_groups.x != 0u;  // the update this check's predecessor opened ran
    if (updated) {
        float change = uintBitsToFloat(status.max_change);
        float before = uintBitsToFloat(status.last_change);
        float last_ratio = uintBitsToFloat(status.ratio);
        float ratio = status.updates >= 2u && before > 0.0 ? change / before : 1.0;
        float r = min(ratio, MAX_RATIO);
#if EXTRAPOLATE
        // The tail's own error: how far the ratio still moves (at least 2%).
        float remaining = change * max(abs(ratio - last_ratio), 0.02) / ((1.0 - r) * (1.0 - r));
        bool trusted = status.updates >= 3u && ratio < MAX_RATIO;
#else
        float remaining = change * r / (1.0 - r);
        bool trusted = status.updates >= 2u;
#endif
        if (trusted && remaining <= probe_grid.convergence.x) status.converged = 1u;
        status.extrapolation = floatBitsToUint(trusted ? r / (1.0 - r) : 0.0);
        status.ratio = floatBitsToUint(ratio);
        status.last_change = status.max_change;
        status.previous_max = status.max_value;
    }
    status.max_change = 0u;
    status.max_value = 0u;
    bool run = status.converged == 0u && float(status.updates) < probe_grid.convergence.y;
    status.relight_groups = uvec4(run ? probe_grid.atlas.w : 0u, 1u, 1u, 0u);
    status.blend_groups = uvec4(run ? probe_grid.atlas.w : 0u, 1u, 1u, 0u);
    if (run) status.updates += 1u;
}
