// How far the probes' updates have come (std430), written once for GLSL and
// C++: shaders/gi_status.glsl wraps the members in the buffer block `status`,
// engine/render/gi_status.hpp in the struct GiStatus, each defining
// GI_STATUS_BEGIN and GI_STATUS_END first (tests/unit/render/test_uniform_layout.cpp
// checks every offset). relight_groups and blend_groups are the indirect
// dispatch arguments of the next update (zero: nothing to do).
#ifndef XILIGHT_GI_STATUS_BLOCK_GLSL
#define XILIGHT_GI_STATUS_BLOCK_GLSL
GI_STATUS_BEGIN
    uint max_change;     // float bits: the largest relative change of any texel in the last update
    uint max_value;      // float bits: the brightest texel the last update wrote
    uint previous_max;   // float bits: the brightest texel of the update before (the floor of relative changes)
    uint updates;        // updates run so far
    uint converged;      // 1 once the estimated remaining error is below the tolerance
    uint last_change;    // float bits: max_change of the last update that ran
    uint ratio;          // float bits: how much the last update changed relative to the one before
    uint extrapolation;  // float bits: the factor gi_extrapolate.comp applies to the last change
    uvec4 relight_groups;
    uvec4 blend_groups;
GI_STATUS_END
#endif
