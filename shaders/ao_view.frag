#version 460
// --show ao: the ambient occlusion of what the camera sees, from its depth
// alone, in place of the lit image, as grey (1: open, 0: enclosed). At each
// pixel's surface point, AO_SAMPLES points of the hemisphere of radius r
// (--radius, seed's hemisphere) about the normal are projected into the
// depth; a point lies in an occluder when the surface the camera sees there
// is nearer than the point, and counts when that surface is within about r
// of the shaded point (farther ones are in front, not around it). The
// normal is the depth's own, taken across the neighbour on the side of the
// nearer surface, so that it does not bend over an edge. Screen-space: what
// the camera cannot see occludes nothing.
#extension GL_GOOGLE_include_directive : require
#include "ao_view.glsl"
#include "frame.glsl"

#if MULTISAMPLED
layout(set = 0, binding = BINDING_AO_DEPTH) uniform sampler2DMS camera_depth;
#define DEPTH_SIZE textureSize(camera_depth)
#else
layout(set = 0, binding = BINDING_AO_DEPTH) uniform sampler2D camera_depth;
#define DEPTH_SIZE textureSize(camera_depth, 0)
#endif
layout(location = 0) out vec4 radiance;

ivec2 size;
mat4 clip_to_world;

float depth_at(ivec2 p) {
    return texelFetch(camera_depth, clamp(p, ivec2(0), size - 1), 0).r;
}

// The surface point the camera sees at pixel `p` with depth `depth`.
vec3 world_at(ivec2 p, float depth) {
    const vec2 ndc = (vec2(p) + 0.5) / vec2(size) * 2.0 - 1.0;
    const vec4 w = clip_to_world * vec4(ndc, depth, 1.0);
    return w.xyz / w.w;
}

// The surface's step from `p` to its neighbour along `step`, taken on the
// side whose neighbour is nearer to `centre` (the same surface, not across an edge).
vec3 surface_step(ivec2 p, ivec2 step, vec3 centre) {
    const ivec2 a = clamp(p + step, ivec2(0), size - 1), b = clamp(p - step, ivec2(0), size - 1);
    const vec3 forward = world_at(a, depth_at(a)) - centre, backward = centre - world_at(b, depth_at(b));
    if (a == p) return backward;
    if (b == p) return forward;
    return dot(forward, forward) < dot(backward, backward) ? forward : backward;
}

void main() {
    size = DEPTH_SIZE;
    const ivec2 p = ivec2(gl_FragCoord.xy);
    const float depth = depth_at(p);
    if (depth >= 1.0) {  // the sky: nothing around it
        radiance = vec4(1.0);
        return;
    }
    clip_to_world = inverse(frame.camera_view_proj);
    const vec3 centre = world_at(p, depth);
    vec3 normal = cross(surface_step(p, ivec2(1, 0), centre), surface_step(p, ivec2(0, 1), centre));
    if (dot(normal, normal) == 0.0) {
        radiance = vec4(1.0);
        return;
    }
    normal = normalize(normal);
    if (dot(normal, towards_viewer(centre)) < 0.0) normal = -normal;
    const vec3 tangent = normalize(abs(normal.y) < 0.9 ? cross(normal, vec3(0.0, 1.0, 0.0)) : cross(normal, vec3(1.0, 0.0, 0.0)));
    const vec3 bitangent = cross(normal, tangent);

    const float r = frame.seed.x;
    const float bias = 0.02 * r;  // the depth's own error and the surface's curvature over a pixel
    // A rotation of the sample pattern per pixel (interleaved gradient noise),
    // so that neighbours' patterns differ: noise in place of banding.
    const float turn = 6.2831853 * fract(52.9829189 * fract(dot(vec2(p), vec2(0.06711056, 0.00583715))));
    float occluded = 0.0;
    for (int i = 0; i < AO_SAMPLES; ++i) {
        // Cosine-distributed over the hemisphere (a golden-angle spiral), at
        // distances spread evenly from 0.1 r to r.
        const float u = (float(i) + 0.5) / float(AO_SAMPLES);
        const float phi = turn + 2.3999632 * float(i);
        const vec3 direction = (tangent * cos(phi) + bitangent * sin(phi)) * sqrt(u) + normal * sqrt(1.0 - u);
        const float reach = mix(0.1, 1.0, fract(float(i) * 0.618034 + 0.5));
        const vec3 point = centre + normal * bias + direction * (r * reach);
        const vec4 clip = frame.camera_view_proj * vec4(point, 1.0);
        if (clip.w <= 0.0) continue;
        const vec2 ndc = clip.xy / clip.w;
        if (any(greaterThan(abs(ndc), vec2(1.0)))) continue;
        const ivec2 q = ivec2((ndc * 0.5 + 0.5) * vec2(size));
        const float seen_depth = depth_at(q);
        if (seen_depth >= 1.0) continue;
        const vec3 seen = world_at(q, seen_depth);
        if (viewer_distance(seen) < viewer_distance(point) - bias) {
            occluded += smoothstep(0.0, 1.0, r / max(distance(seen, centre), 1e-6 * r));
        }
    }
    radiance = vec4(vec3(1.0 - occluded / float(AO_SAMPLES)), 1.0);
}
