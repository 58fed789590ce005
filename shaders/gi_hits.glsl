// What each probe ray hit, captured once (engine/gi/probe_capture.hpp: ProbeRayHit).
#include "bindings.glsl"
struct Hit {
    vec4 position;  // xyz; w: distance, or -1 when the ray left the scene
    vec4 normal;    // xyz: facing the probe; w: 0 on the back of a single-sided surface
    vec4 albedo;
    vec4 emission;  // what is not already a direct light
};
layout(set = 0, binding = BINDING_PROBE_HITS, std430) readonly buffer Hits { Hit hits[]; };
