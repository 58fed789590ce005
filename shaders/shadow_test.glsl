// Tests points against the combined shadow texture written by combine.comp:
// texel .r is the depth (along the light's axis) a point must not exceed to
// be lit, .g the occluder's thickness there (0 when only one layer was seen,
// which then needs a depth bias).
#include "bindings.glsl"
layout(set = 0, binding = BINDING_SHADOW) uniform sampler2DArray shadow_depth;  // every light's maps or cube faces, one per layer

// How much a layer's view is scaled across the light's axis: a cascade's
// zoom, the length of its first row (render/cascades.hpp); 1 for any other layer.
float layer_zoom(int layer) {
    mat4 v = frame.light_views[layer];
    return length(vec3(v[0][0], v[1][0], v[2][0]));
}

// World size of one of the light's shadow-map texels in `layer` at its depth z.
float texel_size(Light l, int layer, float z) { return l.shadow.z > 0.5 ? l.shadow.w / layer_zoom(layer) : l.shadow.w * z; }

// The layer of eye e's maps whose frustum holds x, -1 where none does
// (render/light_view.cpp, shadow_layer): its one map; a directional light's
// first cascade that holds x two texels inside its border, else the whole
// scene's; or the cube face of x's largest coordinate in the light's frame
// (front, right, left, up, down, back).
int shadow_layer(Light l, int e, vec3 x) {
    int first = l.layers.x + e * l.layers.y;
    if (l.layers.y == 1) return first;
    if (l.shadow.z > 0.5) {
        float inside = 1.0 - 4.0 / float(l.layers.z);
        for (int c = 0; c < l.layers.y - 1; ++c) {
            vec2 clip = (l.proj * (frame.light_views[first + c] * vec4(x, 1.0))).xy;  // orthographic: w = 1
            if (max(abs(clip.x), abs(clip.y)) <= inside) return first + c;
        }
        return first + l.layers.y - 1;
    }
    vec3 v = (frame.light_views[first] * vec4(x, 1.0)).xyz;
    vec3 a = abs(v);
    int face;
    if (-v.z >= a.x && -v.z >= a.y) face = 0;
    else if (v.z >= a.x && v.z >= a.y) face = 5;
    else if (a.x >= a.y) face = v.x > 0.0 ? 1 : 2;
    else face = v.y > 0.0 ? 3 : 4;
    return face < l.layers.y ? first + face : -1;
}

// Whether the light has shadow maps: one that shadows nothing has no eyes
// (lighting/shadow_casting.hpp), and every point is lit by it.
bool has_maps(Light l) { return l.layers.w > 0; }

// Where x falls in its layer of eye e's maps: xy the texel coordinates, z the
// depth along the layer's axis, w the layer; w < 0 where no layer holds x.
vec4 shadow_coordinates(Light l, int e, vec3 x) {
    if (!has_maps(l)) return vec4(-1.0);
    int layer = shadow_layer(l, e, x);
    if (layer < 0) return vec4(-1.0);
    vec4 view = frame.light_views[layer] * vec4(x, 1.0);
    float z = -view.z;
    if (z < l.shadow.x || z > l.shadow.y) return vec4(-1.0);
    vec4 clip = l.proj * view;
    vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
    bool cube = l.layers.y > 1 && l.shadow.z < 0.5;  // a cube's faces hold every direction
    if (!cube && (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0))))) return vec4(-1.0);
    // The light's layers use the first texels of the array's (render/frame/shadow_maps.cpp).
    return vec4(uv * float(l.layers.z), z, float(layer));
}

// A combined texel as stored: .r the depth, .g the thickness (combine.comp).
vec2 stored_texel(Light l, ivec2 texel, int layer) {
    // A cube face holds all of its directions: only rounding reaches past its edge.
    texel = clamp(texel, ivec2(0), ivec2(l.layers.z - 1));
    return texelFetch(shadow_depth, ivec3(texel, layer), 0).rg;
}

// The depth a point must not exceed to pass a stored texel: `bias` (a depth)
// is added where the texel saw one surface only, and taken off where it saw a
// surface from behind before any facing the light (combine.comp).
float stored_limit(vec2 stored, float bias) {
    return stored.r + (stored.g > 0.0 ? 0.0 : stored.g < 0.0 ? -bias : bias);
}

// Whether depth z passes the texel: 1 lit, 0 in shadow.
float texel_test(Light l, ivec2 texel, int layer, float z, float bias) {
    return z <= stored_limit(stored_texel(l, texel, layer), bias) ? 1.0 : 0.0;
}

// One tap of a filter: (the test, 1), or (0, 0) where the texel saw nothing
// (+infinity). Such a texel lies beyond the outline of everything the light
// sees, so the point the tap stands for is off every surface, the
// receiver's included: filters leave such taps out. Counted as lit, the taps
// beyond a closed room's outline lit its corners.
vec2 filter_tap(Light l, ivec2 texel, int layer, float z, float bias) {
    vec2 stored = stored_texel(l, texel, layer);
    if (isinf(stored.r)) return vec2(0.0);
    return vec2(z <= stored_limit(stored, bias) ? 1.0 : 0.0, 1.0);
}

// The four texels nearest coordinates c, which the bilinear test blends.
struct Footprint {
    vec2 stored[4];  // corner k at base + (k & 1, k >> 1)
    ivec2 base;
    vec2 blend;      // the bilinear weights of the corners at +1
    int own;         // the corner whose texel holds c
};

Footprint footprint(Light l, vec4 c) {
    Footprint fp;
    vec2 t = c.xy - 0.5;
    fp.base = ivec2(floor(t));
    fp.blend = t - vec2(fp.base);
    ivec2 own = ivec2(floor(c.xy)) - fp.base;  // 0 or 1 on each axis
    fp.own = own.x + 2 * own.y;
    for (int k = 0; k < 4; ++k) fp.stored[k] = stored_texel(l, fp.base + ivec2(k & 1, k >> 1), int(c.w));
    return fp;
}

// Whether depth z lies behind a surface that the light sees from behind with
// nothing facing it before (.g < 0: a wall or ceiling of a room lit from
// outside), in its own texel and in all four nearest but those that saw
// nothing. Such a point is inside what casts the shadow, so no filter or
// spread of samples around it may reach light: past the seam where that
// surface meets the receiver, a neighbouring texel sees it deeper than the
// point. One such texel alone among others facing the light is a rasterized
// edge (a block's side beside its top), not a wall: not counted.
bool behind_a_surface_seen_from_behind(Footprint fp, float z, float bias) {
    vec2 own = fp.stored[fp.own];
    if (own.g >= 0.0 || z <= stored_limit(own, bias)) return false;
    for (int k = 0; k < 4; ++k) {
        if (fp.stored[k].g >= 0.0 && !isinf(fp.stored[k].r)) return false;
    }
    return true;
}

// 1 if x is lit from eye e of the light, 0 if in shadow there. Points no
// layer holds are lit: nothing casts a shadow there (light_view.hpp).
float visibility(int light, int e, vec3 x, float bias_texels) {
    Light l = frame.lights[light];
    vec4 c = shadow_coordinates(l, e, x);
    if (c.w < 0.0) return 1.0;
    return texel_test(l, ivec2(c.xy), int(c.w), c.z, bias_texels * texel_size(l, int(c.w), c.z));
}

// The test at coordinates c (shadow_coordinates), filtered: the four
// nearest texels' tests, blended bilinearly (percentage-closer filtering), so
// that a shadow's edge is a ramp one texel wide rather than a staircase;
// texels that saw nothing are left out (filter_tap).
float filtered_test(Light l, vec4 c, float bias) {
    Footprint fp = footprint(l, c);
    if (behind_a_surface_seen_from_behind(fp, c.z, bias)) return 0.0;
    float lit = 0.0, total = 0.0;
    for (int k = 0; k < 4; ++k) {
        if (isinf(fp.stored[k].r)) continue;
        ivec2 corner = ivec2(k & 1, k >> 1);
        float weight = (corner.x == 1 ? fp.blend.x : 1.0 - fp.blend.x) * (corner.y == 1 ? fp.blend.y : 1.0 - fp.blend.y);
        lit += weight * (c.z <= stored_limit(fp.stored[k], bias) ? 1.0 : 0.0);
        total += weight;
    }
    return total > 0.0 ? lit / total : 1.0;
}

// filtered_test from eye e of the light at surface point x (1 where no layer holds x).
float filtered_visibility(int light, int e, vec3 x, float bias_texels) {
    Light l = frame.lights[light];
    vec4 c = shadow_coordinates(l, e, x);
    if (c.w < 0.0) return 1.0;
    return filtered_test(l, c, bias_texels * texel_size(l, int(c.w), c.z));
}

// Unit direction from p towards eye e of the light.
vec3 eye_vector(int light, int e, vec3 p) {
    Light l = frame.lights[light];
    if (int(l.position.w) == LIGHT_DIRECTIONAL) return -l.direction.xyz;
    return normalize(frame.layer_eye[l.layers.x + e * l.layers.y].xyz - p);
}

// A surface point's test point and bias: a normal offset towards the light
// plus a slope-scaled bias, both in texels, against acne. Returns the bias;
// moves p.
float surface_offset(int light, int e, inout vec3 p, vec3 n) {
    Light l = frame.lights[light];
    if (!has_maps(l)) return 1.0;  // no test follows
    float cos_theta = clamp(dot(n, eye_vector(light, e, p)), 0.05, 1.0);
    float slope = min(sqrt(1.0 - cos_theta * cos_theta) / cos_theta, 8.0);
    int layer = shadow_layer(l, e, p);
    if (layer < 0) layer = l.layers.x + e * l.layers.y;
    float depth = -(frame.light_views[layer] * vec4(p, 1.0)).z;
    float texel = texel_size(l, layer, max(depth, l.shadow.x));
    p += n * (1.5 * texel);
    return 1.0 + slope;
}

// The binary shadow-map test of a surface point from the light's one eye.
float surface_visibility(int light, vec3 p, vec3 n) {
    float bias = surface_offset(light, 0, p, n);
    return visibility(light, 0, p, bias);
}

// behind_a_surface_seen_from_behind at a surface point, from the light's one eye.
bool shadowed_from_behind(int light, vec3 p, vec3 n) {
    float bias = surface_offset(light, 0, p, n);
    Light l = frame.lights[light];
    vec4 c = shadow_coordinates(l, 0, p);
    return c.w >= 0.0 && behind_a_surface_seen_from_behind(footprint(l, c), c.z, bias * texel_size(l, int(c.w), c.z));
}

// Eye e's test of x averaged over a box `width` (at least one) texels
// across: the texel tests at the centres of its four quarters, the depth
// bias grown with their distance by the surface's slope, as in pcf_visibility.
float box_visibility(Light l, int e, vec3 x, float bias_texels, float width) {
    vec4 c = shadow_coordinates(l, e, x);
    if (c.w < 0.0) return 1.0;
    float texel = texel_size(l, int(c.w), c.z);
    float slope = (bias_texels - 1.0) * texel;  // depth per texel across the surface
    float bias = bias_texels * texel + 0.35355 * width * slope;  // each tap lies width / sqrt(8) from x
    float lit = 0.0, taps = 0.0;
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 2; ++x) {
            vec2 tap = filter_tap(l, ivec2(c.xy + (vec2(x, y) - 0.5) * (width / 2.0)), int(c.w), c.z, bias);
            lit += tap.x;
            taps += tap.y;
        }
    }
    return taps > 0.0 ? lit / taps : 1.0;
}

// Where soft tests surface point p (normal n) from the eye in direction w:
// moved by `shift` towards that eye, so that every eye sees past the surface
// along its own ray, and the shadows fall where that eye casts them. (The
// normal offset of surface_offset moves the point across the rays: at
// 512-texel maps it displaced whole penumbrae by several percent of the
// light.) A surface seen at a grazing angle is also lifted along n, by up to
// half the shift as the angle grows, so that it clears its own texels.
vec3 eye_test_point(vec3 p, vec3 n, vec3 w, float shift) {
    return p + shift * (w + 0.5 * (1.0 - max(dot(n, w), 0.0)) * n);
}

// How much of the light's irradiance at p (normal n) the part of the
// emitter around eye e brings, up to a common factor: cosines at both ends
// over the squared distance. An area light's patch is seen at its cosine; a
// ball's faces p. The small floor keeps an average where no eye is above p's
// horizon. Sets w, the unit direction from p to the eye.
float eye_weight(Light l, int e, vec3 p, vec3 n, out vec3 w) {
    vec3 to_eye = frame.layer_eye[l.layers.x + e * l.layers.y].xyz - p;
    float d2 = max(dot(to_eye, to_eye), 1e-30);
    w = to_eye * inversesqrt(d2);
    float emitted = int(l.position.w) == LIGHT_AREA ? max(dot(-w, l.direction.xyz), 0.0) : 1.0;
    return (max(dot(n, w), 0.0) * emitted + 1e-6) / d2;
}

// How much of the light reaches a surface point, 0 to 1 (the soft
// technique): each eye's test, weighted by eye_weight (each eye stands for
// an equal share of the area). With one eye, that eye's filtered test.
// The first four eyes are the emitter's outermost (render/light_views.cpp,
// near its corners): where they agree that p is wholly lit or wholly
// shadowed, so is it taken to be, and the others are not asked. An occluder
// that hides part of the light's middle and none of those four escapes this
// (a thin pole's faint shadow far from it; docs/method.md lists the cases).
// In a penumbra, where they disagree, every eye is asked, each test averaged
// over a box as wide as the widest gaps between the eyes' shadows: the N
// eyes' projections across the light leave gaps up to about side / sqrt(N)
// (side / N along the light's sides, lighting/light_samples.hpp), and eyes
// that far apart cast shadows that far apart times (z - z_blocker) /
// z_blocker, by similar triangles; the N edges then join into one ramp
// instead of N steps. z_blocker is the mean of the combined map's depth
// where the eyes that see p shadowed found an occluder.
float light_visibility(int light, vec3 p, vec3 n) {
    Light l = frame.lights[light];
    int eyes = l.layers.w;
    vec3 x = p;
    float bias = surface_offset(light, 0, x, n);
    if (eyes == 1) return filtered_visibility(light, 0, x, bias);
    // One shift and bias for all eyes: they share the projection, and see p
    // at about the same depth and angle.
    float shift = distance(x, p);
    bool all_lit = true, all_dark = true;
    float blocker_depth = 0.0, depth = 0.0, blockers = 0.0;
    float lit = 0.0, total = 0.0;
    for (int e = 0; e < eyes; ++e) {
        if (e == 4 && (all_lit || all_dark)) break;
        vec3 w;
        float weight = eye_weight(l, e, p, n, w);
        vec4 c = shadow_coordinates(l, e, eye_test_point(p, n, w, shift));
        float v = 1.0;
        if (c.w >= 0.0) {
            v = filtered_test(l, c, bias * texel_size(l, int(c.w), c.z));
            float stored = stored_texel(l, ivec2(c.xy), int(c.w)).r;
            if (v < 1.0 && stored < c.z) {
                blocker_depth += stored;
                depth += c.z;
                blockers += 1.0;
            }
        }
        all_lit = all_lit && v == 1.0;
        all_dark = all_dark && v == 0.0;
        lit += weight * v;
        total += weight;
    }
    if (all_lit) return 1.0;
    if (all_dark) return 0.0;
    if (blockers == 0.0) return lit / total;
    blocker_depth /= blockers;
    depth /= blockers;
    float gap = 1.7724539 * l.cones.z / sqrt(float(eyes));  // the emitter's side, sqrt(area), over sqrt(N)
    float width = gap * (depth - blocker_depth) / max(blocker_depth, 1e-6) / texel_size(l, l.layers.x, depth);
    // Steps no wider than a texel are already joined by the filtered test's own ramp.
    if (width < 1.0) return lit / total;
    width = min(width, 32.0);
    lit = 0.0;
    for (int e = 0; e < eyes; ++e) {
        vec3 w;
        float weight = eye_weight(l, e, p, n, w);
        lit += weight * box_visibility(l, e, eye_test_point(p, n, w, shift), bias, width);
    }
    return lit / total;
}

// Percentage-closer filtering (Reeves et al. 1987): the share of a k x k
// block of texels around a surface point's that the point passes, from the
// light's one eye. A texel `d` texels away is compared with the depth bias
// grown by d times the surface's slope, so that a surface at a grazing angle
// does not shadow itself across the block.
float pcf_visibility(int light, vec3 p, vec3 n, int k) {
    Light l = frame.lights[light];
    float bias_texels = surface_offset(light, 0, p, n);
    vec4 c = shadow_coordinates(l, 0, p);
    if (c.w < 0.0) return 1.0;
    float texel = texel_size(l, int(c.w), c.z);
    float slope = (bias_texels - 1.0) * texel;  // depth per texel across the surface
    ivec2 centre = ivec2(c.xy);
    float lit = 0.0, taps = 0.0;
    for (int y = 0; y < k; ++y) {
        for (int x = 0; x < k; ++x) {
            ivec2 offset = ivec2(x, y) - k / 2;
            float bias = bias_texels * texel + length(vec2(offset)) * slope;
            vec2 tap = filter_tap(l, centre + offset, int(c.w), c.z, bias);
            lit += tap.x;
            taps += tap.y;
        }
    }
    return taps > 0.0 ? lit / taps : 1.0;
}

// Percentage-closer soft shadows (Fernando 2005) on the combined map: a
// blocker search over the texels that the light's disc (cones.z) covers
// seen from p through the near plane, then PCF over the penumbra width that
// the mean blocker depth gives by similar triangles,
// w = radius (z - z_blocker) / z_blocker. Punctual lights (radius 0) get one
// texel's PCF. The sample grids are fixed: 4 x 4 to search, 6 x 6 to filter.
float pcss_visibility(int light, vec3 p, vec3 n) {
    Light l = frame.lights[light];
    float bias_texels = surface_offset(light, 0, p, n);
    vec4 c = shadow_coordinates(l, 0, p);
    if (c.w < 0.0) return 1.0;
    int layer = int(c.w);
    float z = c.z;
    float texel = texel_size(l, layer, z);  // world size of one texel at p's depth
    float bias = bias_texels * texel;
    float slope = (bias_texels - 1.0) * texel;  // depth per texel across the surface, as in pcf
    float radius = l.cones.z;
    float search = clamp(radius * (z - l.shadow.x) / (l.shadow.x * texel), 1.0, 64.0);
    float blockers = 0.0, blocker_depth = 0.0;
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x) {
            vec2 offset = (vec2(x, y) - 1.5) / 1.5 * search;
            // A blocker is what the filter's own test finds in shadow (a wall
            // seen from behind included: its texels take the bias off).
            vec2 stored = stored_texel(l, ivec2(c.xy + offset), layer);
            if (stored_limit(stored, bias + length(offset) * slope) < z) {
                blockers += 1.0;
                blocker_depth += stored.r;
            }
        }
    }
    if (blockers == 0.0) return 1.0;
    blocker_depth /= blockers;
    // Where p's own texel is blocked, its blocker bounds the penumbra: beside
    // a blocker that touches p (a wall's foot seen from behind, the room's
    // outline in the map) the mean of farther blockers would widen the filter
    // past that outline, into texels that see nothing, and light p.
    vec2 own = stored_texel(l, ivec2(c.xy), layer);
    if (stored_limit(own, bias) < z) blocker_depth = max(blocker_depth, own.r);
    float width = clamp(radius * (z - blocker_depth) / (blocker_depth * texel), 1.0, 64.0);
    float lit = 0.0, taps = 0.0;
    for (int y = 0; y < 6; ++y) {
        for (int x = 0; x < 6; ++x) {
            vec2 offset = (vec2(x, y) - 2.5) / 2.5 * width;
            vec2 tap = filter_tap(l, ivec2(c.xy + offset), layer, z, bias + length(offset) * slope);
            lit += tap.x;
            taps += tap.y;
        }
    }
    return taps > 0.0 ? lit / taps : 1.0;
}
