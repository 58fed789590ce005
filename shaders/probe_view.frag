#version 460
// A probe's sphere shaded by the probe itself: at each point of the sphere,
// the irradiance the probe stores for that normal, as a white diffuse surface
// would reflect it (E / pi). Switched-off probes are dark red.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "frame.glsl"
#include "octahedral.glsl"
#include "probe_layout.glsl"  // the atlas layout; the probes' data come from the vertex stage

const float PI = 3.14159265358979;
layout(set = 0, binding = BINDING_PROBE_IRRADIANCE) uniform sampler2D probe_irradiance;
layout(location = 0) in vec2 corner;
layout(location = 1) flat in uint probe;
layout(location = 2) flat in vec3 right_axis;
layout(location = 3) flat in vec3 up_axis;
layout(location = 4) flat in vec3 towards_camera;
layout(location = 5) flat in float probe_on;
layout(location = 0) out vec4 radiance;

void main() {
    float r2 = dot(corner, corner);
    if (r2 > 1.0) discard;
    if (probe_on == 0.0) {
        radiance = vec4(0.25, 0.0, 0.0, 1.0);
        return;
    }
    vec3 n = normalize(corner.x * right_axis + corner.y * up_axis + sqrt(1.0 - r2) * towards_camera);
    vec2 uv = probe_tile_uv(probe, n, probe_grid.atlas.y, probe_grid.atlas_size.xy);
    radiance = vec4(textureLod(probe_irradiance, uv, 0.0).rgb / PI, 1.0);
}
