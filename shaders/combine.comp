#version 460
// Combines the two shadow maps into the texture the forward pass tests.
// front_faces: depth of the nearest surface facing the light (back faces culled);
// back_faces: depth of the nearest surface facing away (front faces culled).
// Output .r: the depth a point may reach and still be lit; .g: thickness.
//  - both layers, back behind front: a closed occluder; test against the
//    midpoint between entry and exit (Woo 1992), which needs no depth bias;
//  - a surface seen from behind (a single-sided wall of a room lit from
//    outside) and nothing facing the light before it: that surface, with
//    .g = -1 so that the forward pass takes its bias off rather than adding
//    it. Whatever is behind it is in its shadow, right up to where the two
//    meet (the seams of a room built of quads, which an added bias lit); a
//    surface facing the light is never in this layer itself, so it cannot
//    shadow itself here;
//  - one layer only (open, single-sided geometry such as the Cornell box's
//    walls) or both at one depth (a double-sided surface): that surface,
//    with .g = 0 so the forward pass adds a bias. Taking the nearer of the
//    two keeps single-sided occluders opaque from both sides: no light leaks
//    through them.
//  - nothing: lit (+infinity).
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "frame.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
// One layer per map or cube face of each light (render/light_view.hpp); z of the dispatch is the layer.
layout(set = 0, binding = BINDING_COMBINE_FRONT_FACES) uniform sampler2DArray front_faces;
layout(set = 0, binding = BINDING_COMBINE_BACK_FACES) uniform sampler2DArray back_faces;
layout(set = 0, binding = BINDING_COMBINE_OUTPUT, rg32f) uniform writeonly image2DArray combined;

// Hardware depth, reversed (1 at near .. 0 at far, light_view.cpp), back to
// linear depth along the axis of the light `shadow` belongs to.
float linear_depth(vec4 shadow, float d) {
    float near = shadow.x, far = shadow.y;
    if (shadow.z > 0.5) return far - d * (far - near);
    return near * far / (near + d * (far - near));
}

// The nearest surface seen from behind, with nothing facing the light before
// it, among the eight neighbours of `texel` (0: none).
float nearest_from_behind(ivec3 texel) {
    ivec2 last = imageSize(combined).xy - 1;
    float nearest = 0.0;
    for (int y = -1; y <= 1; ++y) {
        for (int x = -1; x <= 1; ++x) {
            ivec3 at = ivec3(clamp(texel.xy + ivec2(x, y), ivec2(0), last), texel.z);
            float front = texelFetch(front_faces, at, 0).r;
            float back = texelFetch(back_faces, at, 0).r;
            if (back > front) nearest = max(nearest, back);
        }
    }
    return nearest;
}

void main() {
    ivec3 texel = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(texel, imageSize(combined)))) return;
    vec4 shadow = frame.lights[int(frame.layer_eye[texel.z].w)].shadow;
    float front = texelFetch(front_faces, texel, 0).r;
    float back = texelFetch(back_faces, texel, 0).r;
    const float INF = uintBitsToFloat(0x7f800000u);
    vec2 result = vec2(INF, 0.0);
    // The maps are cleared to 0, the far plane; a smaller value is deeper.
    bool has_front = front > 0.0, has_back = back > 0.0;
    if (has_front && has_back && back < front) {
        float entry = linear_depth(shadow, front), exit = linear_depth(shadow, back);
        result = vec2(0.5 * (entry + exit), exit - entry);
    } else if (has_back && back > front) {
        result = vec2(linear_depth(shadow, back), -1.0);
    } else if (has_front || has_back) {
        result = vec2(linear_depth(shadow, max(front, back)), 0.0);
    } else {
        // An empty texel beside a surface seen from behind: the rasterizer
        // left that surface's edge out of it, and a receiver just behind the
        // edge (a wall below a ceiling it meets) falls here.
        float beside = nearest_from_behind(texel);
        if (beside > 0.0) result = vec2(linear_depth(shadow, beside), -1.0);
    }
    imageStore(combined, texel, vec4(result, 0.0, 0.0));
}
