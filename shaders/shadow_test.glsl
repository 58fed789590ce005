// Tests points against the combined shadow texture written by combine.comp:
// texel .r is the depth (along the light's axis) a point must not exceed to
// be lit, .g the occluder's thickness there (0 when only one layer was seen,
// which then needs a depth bias).
layout(set = 0, binding = 1) uniform sampler2DArray shadow_depth;  // every light's maps or cube faces, one per layer

// World size of one of the light's shadow-map texels at its depth z.
float texel_size(Light l, float z) { return l.shadow.w * (l.shadow.z > 0.5 ? 1.0 : z); }

// The layer whose frustum holds x, -1 where none does (render/light_view.cpp,
// shadow_layer): the light's one map, or the cube face of x's largest
// coordinate in the light's frame (front, right, left, up, down, back).
int shadow_layer(Light l, vec3 x) {
    int first = l.layers.x;
    if (l.layers.y == 1) return first;
    vec3 v = (frame.light_views[first] * vec4(x, 1.0)).xyz;
    vec3 a = abs(v);
    int face;
    if (-v.z >= a.x && -v.z >= a.y) face = 0;
    else if (v.z >= a.x && v.z >= a.y) face = 5;
    else if (a.x >= a.y) face = v.x > 0.0 ? 1 : 2;
    else face = v.y > 0.0 ? 3 : 4;
    return face < l.layers.y ? first + face : -1;
}

float light_depth(Light l, vec3 x) {
    int layer = shadow_layer(l, x);
    return -(frame.light_views[layer < 0 ? l.layers.x : layer] * vec4(x, 1.0)).z;
}

// 1 if x is lit by the light, 0 if in its shadow. Points no layer holds are
// lit: nothing casts a shadow there (light_view.hpp).
float visibility(int light, vec3 x, float bias_texels) {
    Light l = frame.lights[light];
    int layer = shadow_layer(l, x);
    if (layer < 0) return 1.0;
    vec4 view = frame.light_views[layer] * vec4(x, 1.0);
    float z = -view.z;
    if (z < l.shadow.x || z > l.shadow.y) return 1.0;
    vec4 clip = l.proj * view;
    vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
    if (l.layers.y == 1 && (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0))))) return 1.0;
    // A cube face holds all of its directions: only rounding reaches past its edge.
    // The light's layers use the first texels of the array's (render/shadow_passes.cpp).
    int size = l.layers.z;
    ivec2 texel = clamp(ivec2(uv * float(size)), ivec2(0), ivec2(size - 1));
    vec2 stored = texelFetch(shadow_depth, ivec3(texel, layer), 0).rg;
    float limit = stored.r + (stored.g > 0.0 ? 0.0 : bias_texels * texel_size(l, z));
    return z <= limit ? 1.0 : 0.0;
}

// The binary shadow-map test of a surface point: normal offset towards the
// light plus a slope-scaled bias, both in texels, against acne.
float surface_visibility(int light, vec3 p, vec3 n) {
    Light l = frame.lights[light];
    vec3 towards = light_vector(light, p);
    float cos_theta = clamp(dot(n, towards), 0.05, 1.0);
    float slope = min(sqrt(1.0 - cos_theta * cos_theta) / cos_theta, 8.0);
    float texel = texel_size(l, max(light_depth(l, p), l.shadow.x));
    vec3 offset = p + n * (1.5 * texel);
    return visibility(light, offset, 1.0 + slope);
}
