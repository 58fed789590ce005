// The octahedral map: a unit sphere folded onto the square [-1, 1]^2. The C++
// twin is engine/gi/octahedral.cpp; the two must stay the same.

// ±1, never 0: a sign of 0 on an axis would fold axis-aligned directions
// onto the square's centre instead of its corners.
vec2 sign_not_zero(vec2 v) { return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }

vec2 octahedral_encode(vec3 d) {
    vec2 p = d.xy / (abs(d.x) + abs(d.y) + abs(d.z));
    return d.z >= 0.0 ? p : (1.0 - abs(p.yx)) * sign_not_zero(p);
}

vec3 octahedral_decode(vec2 s) {
    vec3 v = vec3(s, 1.0 - abs(s.x) - abs(s.y));
    if (v.z < 0.0) v.xy = (1.0 - abs(v.yx)) * sign_not_zero(v.xy);
    return normalize(v);
}
