// The indirect irradiance at a full-resolution pixel from gi_gather.comp's
// reduced-resolution samples: the 2 x 2 nearest, each weighted bilinearly
// and by whether it lies on the pixel's surface (same plane, same facing), a
// joint-bilateral upsampling. Where no sample shares the surface (a few
// pixels at silhouettes of small or thin objects) the nearest plane's sample
// stands in: evaluating the probes there instead would cost every pixel, since
// the code would be there for all of them. Needs frame.glsl.
#include "bindings.glsl"
#include "probe_grid.glsl"
layout(set = 0, binding = BINDING_GATHERED_IRRADIANCE) uniform sampler2D gathered_irradiance;
layout(set = 0, binding = BINDING_GATHERED_PLANE) uniform sampler2D gathered_plane;

vec3 indirect_irradiance(vec3 p, vec3 n, vec2 frag_coord) {
    ivec2 low_size = textureSize(gathered_irradiance, 0);
    vec2 scale = vec2(low_size) / probe_grid.image_size.xy;  // reduced over full resolution
    vec2 at = frag_coord * scale - 0.5;
    ivec2 base = ivec2(floor(at));
    vec2 f = at - vec2(base);
    // Off the plane by more than this is another surface.
    float tolerance = 0.02 * min(probe_grid.spacing.x, min(probe_grid.spacing.y, probe_grid.spacing.z));
    vec3 sum = vec3(0.0);
    float total = 0.0;
    vec3 nearest = vec3(0.0);
    float nearest_off = uintBitsToFloat(0x7f800000u);
    for (int i = 0; i < 4; ++i) {
        ivec2 offset = ivec2(i & 1, i >> 1);
        ivec2 texel = clamp(base + offset, ivec2(0), low_size - 1);
        vec4 plane = texelFetch(gathered_plane, texel, 0);
        if (plane.w == 0.0) continue;
        vec4 sample_e = texelFetch(gathered_irradiance, texel, 0);
        float off_plane = abs(dot(plane.xyz, p) - sample_e.a);
        float facing = dot(plane.xyz, n);
        if (off_plane < nearest_off) {
            nearest_off = off_plane;
            nearest = sample_e.rgb;
        }
        if (off_plane > tolerance || facing < 0.9) continue;
        vec2 bilinear = mix(1.0 - f, f, vec2(offset));
        float w = bilinear.x * bilinear.y * facing * facing + 1e-6;
        sum += w * sample_e.rgb;
        total += w;
    }
    return total > 0.0 ? sum / total : nearest;
}
