// The octahedral map (Cigolle et al. 2014): a unit sphere folded onto the
// square [-1, 1]^2, as the probes' irradiance tiles store it. One source for
// GLSL and C++: engine/gi/octahedral.cpp includes this file inside a namespace
// that uses glm, so the shaders and the CPU's probe code fold alike. Written
// in the subset both languages read (brdf.glsl's header says which): no
// swizzles, every literal beside a vector or a GLM function given its type.
#ifndef XILIGHT_OCTAHEDRAL_GLSL
#define XILIGHT_OCTAHEDRAL_GLSL

// ±1, never 0: a sign of 0 on an axis would fold axis-aligned directions
// onto the square's centre instead of its corners.
vec2 sign_not_zero(vec2 v) { return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }

// Square coordinates in [-1, 1]^2 of a unit direction.
vec2 octahedral_encode(vec3 d) {
    vec2 p = vec2(d.x, d.y) / (abs(d.x) + abs(d.y) + abs(d.z));
    return d.z >= 0.0 ? p : (vec2(1.0) - abs(vec2(p.y, p.x))) * sign_not_zero(p);
}

// The unit direction of square coordinates in [-1, 1]^2.
vec3 octahedral_decode(vec2 s) {
    vec3 v = vec3(s.x, s.y, float(1.0) - abs(s.x) - abs(s.y));  // float(): in C++ a bare 1.0 would make it double
    if (v.z < 0.0) {
        vec2 folded = (vec2(1.0) - abs(vec2(v.y, v.x))) * sign_not_zero(vec2(v.x, v.y));
        v = vec3(folded.x, folded.y, v.z);
    }
    return normalize(v);
}

#endif
