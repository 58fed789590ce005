// Tests points against the combined shadow texture written by combine.comp:
// texel .r is the depth (along the light's axis) a point must not exceed to
// be lit, .g the occluder's thickness there (0 when only one layer was seen,
// which then needs a depth bias).
layout(set = 0, binding = 1) uniform sampler2D shadow_depth;

// World size of one shadow-map texel at light depth z.
float texel_size(float z) { return frame.shadow.w * (frame.shadow.z > 0.5 ? 1.0 : z); }

// 1 if x is lit, 0 if in shadow. Points outside the light's frustum are lit.
float visibility(vec3 x, float bias_texels) {
    vec4 view = frame.light_view * vec4(x, 1.0);
    float z = -view.z;
    if (z < frame.shadow.x || z > frame.shadow.y) return 1.0;
    vec4 clip = frame.light_proj * view;
    vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0)))) return 1.0;
    vec2 texel = texelFetch(shadow_depth, ivec2(uv * frame.seed.z), 0).rg;
    float limit = texel.r + (texel.g > 0.0 ? 0.0 : bias_texels * texel_size(z));
    return z <= limit ? 1.0 : 0.0;
}

float light_depth(vec3 x) { return -(frame.light_view * vec4(x, 1.0)).z; }

// The binary shadow-map test of a surface point: normal offset towards the
// light plus a slope-scaled bias, both in texels, against acne.
float surface_visibility(vec3 p, vec3 n) {
    vec3 l = light_vector(p);
    float cos_theta = clamp(dot(n, l), 0.05, 1.0);
    float slope = min(sqrt(1.0 - cos_theta * cos_theta) / cos_theta, 8.0);
    float texel = texel_size(max(light_depth(p), frame.shadow.x));
    vec3 offset = p + n * (1.5 * texel);
    return visibility(offset, 1.0 + slope);
}
