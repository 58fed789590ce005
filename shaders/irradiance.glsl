// Direct irradiance at a point, in the same units as the light (the C++
// reference is engine/lighting/area_light.cpp, tested against an integral).

const float PI = 3.14159265358979;

// The cosine-weighted solid angle of one emitter triangle seen from p with
// normal n: Lambert's formula for polygons after clipping the triangle to the
// part above p's tangent plane. The emitter is one-sided.
float triangle_form_factor(vec3 a, vec3 b, vec3 c, vec3 p, vec3 n) {
    vec3 face = cross(b - a, c - a);
    float area2 = length(face);
    float reach = max(max(distance(a, p), distance(b, p)), distance(c, p));
    if (area2 == 0.0 || dot(face / area2, p - a) <= 1e-6 * reach) return 0.0;  // behind or on the emitter

    vec3 corners[3] = vec3[](a, b, c);
    vec3 clipped[4];
    int count = 0;
    for (int i = 0; i < 3; ++i) {
        vec3 here = corners[i];
        vec3 next = corners[(i + 1) % 3];
        float h0 = dot(n, here - p);
        float h1 = dot(n, next - p);
        if (h0 >= 0.0) clipped[count++] = here;
        if ((h0 > 0.0 && h1 < 0.0) || (h0 < 0.0 && h1 > 0.0)) clipped[count++] = here + (next - here) * (h0 / (h0 - h1));
    }
    if (count < 3) return 0.0;

    float sum = 0.0;
    for (int i = 0; i < count; ++i) {
        vec3 from = clipped[i];
        vec3 to = clipped[(i + 1) % count];
        vec3 edge_normal = cross(to - from, from - p);
        float s = length(edge_normal);
        if (s > 0.0) sum += atan(s, dot(from - p, to - p)) * dot(n, edge_normal) / s;
    }
    float ff = 0.5 * sum;
    return isnan(ff) ? 0.0 : clamp(ff, 0.0, PI);
}

// Irradiance from the frame's light `light` at p (normal n), ignoring occlusion.
vec3 direct_irradiance(int light, vec3 p, vec3 n) {
    Light l = frame.lights[light];
    int type = int(l.position.w);
    if (type == LIGHT_AREA) {
        float ff = 0.0;
        for (int t = l.emitter.x; t < l.emitter.x + l.emitter.y; ++t) {
            ff += triangle_form_factor(frame.emitter[3 * t].xyz, frame.emitter[3 * t + 1].xyz,
                                       frame.emitter[3 * t + 2].xyz, p, n);
        }
        return l.color.rgb * ff;
    }
    if (type == LIGHT_DIRECTIONAL) return l.color.rgb * max(dot(n, -l.direction.xyz), 0.0);
    vec3 to_light = l.position.xyz - p;
    float d2 = max(dot(to_light, to_light), 1e-30);
    vec3 towards = to_light * inversesqrt(d2);
    float falloff = 1.0;
    if (type == LIGHT_SPOT) {
        float cos_angle = dot(-towards, l.direction.xyz);
        falloff = smoothstep(l.cones.x, max(l.cones.y, l.cones.x + 1e-4), cos_angle);
    }
    return l.color.rgb * falloff * max(dot(n, towards), 0.0) / d2;
}

// Unit direction from p towards the light (its centroid for an area light).
vec3 light_vector(int light, vec3 p) {
    Light l = frame.lights[light];
    if (int(l.position.w) == LIGHT_DIRECTIONAL) return -l.direction.xyz;
    return normalize(l.position.xyz - p);
}
