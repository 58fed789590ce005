// The glTF 2.0 metallic-roughness BRDF (glTF 2.0 specification, Appendix B)
// and its split-sum ambient specular term: one source that compiles both as
// GLSL (#include "brdf.glsl" under GL_GOOGLE_include_directive) and as C++
// with GLM (engine/lighting/brdf.hpp includes it inside a namespace that uses
// glm), so that the forward shader evaluates exactly what the unit tests
// check (tests/unit/lighting/test_brdf.cpp; formulas and measured numbers in
// docs/brdf.md).
//
// It is written in the subset of the two languages that means the same in
// both: vec3 and float, dot, cross, sqrt, min, max, mix on float or vec3
// arguments, no parameter qualifiers, no swizzles, no #version. In C++ a
// literal such as 1.0 is a double; GLM's function templates and vec3-scalar
// operators do not accept a double beside a float, so every literal that
// meets a vec3 or a GLM function is given its type first (vec3(1.0),
// float(1.0)); plain float arithmetic with literals is fine in both.
#ifndef XILIGHT_BRDF_GLSL
#define XILIGHT_BRDF_GLSL

// Pi for this file only. irradiance.glsl, probe_view.frag and gi_relight.comp
// declare `const float PI`, which `#ifndef PI` cannot see: a PI macro defined
// here would turn a later `const float PI = ...` into a syntax error, and in
// C++ it would leak into every file that includes brdf.hpp. Hence a name of
// its own, which also works whichever of these files is included first.
#ifndef XILIGHT_BRDF_PI
#define XILIGHT_BRDF_PI 3.14159265358979
#endif

// Empty in GLSL; brdf.hpp makes it `inline` so that C++ files including the
// header share one definition of each function.
#ifndef XILIGHT_BRDF_FUNCTION
#define XILIGHT_BRDF_FUNCTION
#endif

// The smallest alpha (= roughness^2) the BRDF uses: roughness 0 would make D a
// delta and divide by zero. alpha 1e-3 (roughness 0.032) keeps D finite,
// D <= 1 / (pi alpha^2) = 3.2e5; every smaller roughness is shaded as 0.032.
#ifndef XILIGHT_BRDF_MIN_ALPHA
#define XILIGHT_BRDF_MIN_ALPHA 1e-3
#endif

XILIGHT_BRDF_FUNCTION float gltf_brdf_saturate(float x)
{
    return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
}

// c_diff = mix(base_color, black, metallic): metals have no diffuse part.
XILIGHT_BRDF_FUNCTION vec3 gltf_diffuse_color(vec3 base_color, float metallic)
{
    return mix(base_color, vec3(0.0), metallic);
}

// f0 = mix(0.04, base_color, metallic): reflectance at normal incidence.
XILIGHT_BRDF_FUNCTION vec3 gltf_f0(vec3 base_color, float metallic)
{
    return mix(vec3(0.04), base_color, metallic);
}

// KHR_materials_ior and KHR_materials_specular: a dielectric reflects
// dielectric_f0 = min(((ior - 1) / (ior + 1))^2 specularColor, 1) at normal
// incidence (0.04 for glTF's ior 1.5), and its specular lobe is weighted by
// specularFactor, which the diffuse part gives back; metals keep all of
// theirs. The weight of the whole lobe is mix(specularFactor, 1, metallic),
// written so that specularFactor 1 gives exactly 1.
XILIGHT_BRDF_FUNCTION vec3 gltf_f0_of(vec3 base_color, float metallic, vec3 dielectric_f0)
{
    return mix(dielectric_f0, base_color, metallic);
}
XILIGHT_BRDF_FUNCTION float gltf_specular_weight(float specular_factor, float metallic)
{
    return specular_factor + (1.0 - specular_factor) * metallic;
}

// alpha = roughness^2, at least XILIGHT_BRDF_MIN_ALPHA.
XILIGHT_BRDF_FUNCTION float gltf_alpha(float roughness)
{
    float r = gltf_brdf_saturate(roughness);
    return max(r * r, float(XILIGHT_BRDF_MIN_ALPHA));
}

// (1 - x)^5 for Schlick's Fresnel term, x in [0, 1].
XILIGHT_BRDF_FUNCTION float gltf_schlick_weight(float x)
{
    float m = 1.0 - gltf_brdf_saturate(x);
    float m2 = m * m;
    return m2 * m2 * m;
}

// f(l, v) of glTF's metallic-roughness material, without the cosine n.l:
//   F        = f0 + (1 - f0) (1 - |v.h|)^5
//   f_diff   = (1 - F) c_diff / pi
//   D        = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2)
//   Vis      = 1 / ((|n.l| + sqrt(alpha^2 + (1 - alpha^2) (n.l)^2))
//                   (|n.v| + sqrt(alpha^2 + (1 - alpha^2) (n.v)^2)))
//   f        = f_diff + F D Vis
// (Vis is Smith's separable masking-shadowing G divided by 4 |n.l| |n.v|).
// n, l, v are unit vectors, l and v pointing away from the surface. Zero when
// l or v is on or below the surface (n.l <= 0 or n.v <= 0).
// gltf_brdf with KHR_materials_ior's and KHR_materials_specular's dielectric
// f0 and specular weight (gltf_f0_of, gltf_specular_weight):
//   f = (1 - w F) c_diff / pi + w F D Vis,  F from f0 = mix(dielectric_f0, base, metallic).
// dielectric_f0 = 0.04 and specular_factor = 1 give gltf_brdf's value exactly.
XILIGHT_BRDF_FUNCTION vec3 gltf_specular_brdf(vec3 base_color, float metallic, float roughness, vec3 dielectric_f0,
                                              float specular_factor, vec3 n, vec3 l, vec3 v)
{
    float n_dot_l = dot(n, l);
    float n_dot_v = dot(n, v);
    if (n_dot_l <= 0.0 || n_dot_v <= 0.0) return vec3(0.0);

    // |l + v| >= n.(l + v) > 0 here, so l = -v has already returned; the test
    // below keeps h finite even for inputs that are not quite unit vectors.
    vec3 sum = l + v;
    float sum_length_squared = dot(sum, sum);
    if (sum_length_squared <= 1e-30) return vec3(0.0);
    vec3 h = sum / sqrt(sum_length_squared);
    float n_dot_h = gltf_brdf_saturate(dot(n, h));
    float v_dot_h = gltf_brdf_saturate(dot(v, h));  // v.h = l.h >= 0 for the half vector

    float alpha = gltf_alpha(roughness);
    float alpha2 = alpha * alpha;
    vec3 f0 = gltf_f0_of(base_color, metallic, dielectric_f0);
    vec3 c_diff = gltf_diffuse_color(base_color, metallic);

    vec3 fresnel = (f0 + (vec3(1.0) - f0) * gltf_schlick_weight(v_dot_h)) * gltf_specular_weight(specular_factor, metallic);

    // D's (n.h)^2 (alpha^2 - 1) + 1, written as |n x h|^2 + (n.h)^2 alpha^2
    // (equal for unit n and h): near the lobe's peak 1 - (n.h)^2 is about
    // alpha^2, and forming it from a float n.h loses most of its digits
    // (roughness 0.05: several percent of D); the cross product keeps them.
    // It is at least alpha^2 > 0.
    vec3 n_cross_h = cross(n, h);
    float d_denominator = dot(n_cross_h, n_cross_h) + n_dot_h * n_dot_h * alpha2;
    float distribution = alpha2 / (XILIGHT_BRDF_PI * d_denominator * d_denominator);

    // Both factors are at least alpha > 0, so grazing angles stay finite.
    float visibility_l = n_dot_l + sqrt(alpha2 + (1.0 - alpha2) * n_dot_l * n_dot_l);
    float visibility_v = n_dot_v + sqrt(alpha2 + (1.0 - alpha2) * n_dot_v * n_dot_v);
    float visibility = 1.0 / (visibility_l * visibility_v);

    float inv_pi = 1.0 / XILIGHT_BRDF_PI;
    vec3 f_diffuse = (vec3(1.0) - fresnel) * c_diff * inv_pi;
    vec3 f_specular = fresnel * (distribution * visibility);
    return f_diffuse + f_specular;
}

// glTF's own BRDF: ior 1.5, specular 1.
XILIGHT_BRDF_FUNCTION vec3 gltf_brdf(vec3 base_color, float metallic, float roughness, vec3 n, vec3 l, vec3 v)
{
    return gltf_specular_brdf(base_color, metallic, roughness, vec3(0.04), 1.0, n, l, v);
}

// KHR_materials_clearcoat's dielectric coat (ior 1.5, so f0 = 0.04) about
// its normal n: its lobe D_c Vis_c (rgb) and its weight clearcoat Fc (a),
//   Fc = 0.04 + 0.96 (1 - |v.h|)^5,
// D_c and Vis_c those of gltf_brdf at the coat's roughness. Weight 0 where
// there is no coat or l or v is below it.
XILIGHT_BRDF_FUNCTION vec4 gltf_clearcoat_lobe(float clearcoat, float clearcoat_roughness, vec3 n, vec3 l, vec3 v)
{
    vec3 sum = l + v;
    float sum_length_squared = dot(sum, sum);
    if (clearcoat <= 0.0 || dot(n, l) <= 0.0 || dot(n, v) <= 0.0 || sum_length_squared <= 1e-30) return vec4(0.0);
    vec3 h = sum / sqrt(sum_length_squared);
    float coat_fresnel = 0.04 + 0.96 * gltf_schlick_weight(gltf_brdf_saturate(dot(v, h)));
    // A white metal of the coat's roughness is F = 1: its value is D_c Vis_c.
    return vec4(gltf_brdf(vec3(1.0), 1.0, clearcoat_roughness, n, l, v), clearcoat * coat_fresnel);
}

// The coat over the material's BRDF value f, as the extension writes it,
// mix(f, coat, clearcoat Fc), with one normal for both:
//   f_coated = f (1 - clearcoat Fc) + clearcoat Fc D_c Vis_c.
// clearcoat = 0 returns f exactly. (forward.frag mixes the lobes itself,
// each with its own normal's cosine.)
XILIGHT_BRDF_FUNCTION vec3 gltf_clearcoat_over(vec3 f, float clearcoat, float clearcoat_roughness, vec3 n, vec3 l,
                                               vec3 v)
{
    vec4 coat = gltf_clearcoat_lobe(clearcoat, clearcoat_roughness, n, l, v);
    if (coat.w <= 0.0) return f;
    return f * float(1.0 - coat.w) + vec3(coat) * coat.w;
}

// The coat in a uniform environment: the base keeps this share of what it
// reflects towards v, 1 - clearcoat Fc(n.v), and the coat adds clearcoat
// times its own specular albedo, gltf_ambient_specular(vec3(0.04),
// clearcoat_roughness, n.v).
XILIGHT_BRDF_FUNCTION float gltf_clearcoat_ambient_weight(float clearcoat, float n_dot_v)
{
    return 1.0 - clearcoat * (0.04 + 0.96 * gltf_schlick_weight(n_dot_v));
}

// c0 + x c1 + x^2 c2 + x^3 c3 + x^4 c4, by Horner's rule.
XILIGHT_BRDF_FUNCTION float gltf_brdf_polynomial(float x, float c0, float c1, float c2, float c3, float c4)
{
    return c0 + x * (c1 + x * (c2 + x * (c3 + x * c4)));
}

// The fraction of a uniform environment's radiance that the specular lobe
// reflects towards v: the directional albedo of gltf_brdf's specular term,
//   E(f0) = integral over l of F D Vis (n.l) = f0 E1 + (1 - f0) B,
// the DFG term of the split-sum approximation (scale E1 - B, bias B), where
// E1 is the albedo with F = 1 (what D and Vis keep) and B the albedo with
// F = (1 - v.h)^5. Both are a fit of this file's own BRDF (Karis's
// EnvBRDFApprox was made for another masking term and misses E1 by up to
// 0.19): least-squares polynomials, driven to minimax, in the roughness r and
//   y = n.v / (n.v + alpha),
// which follows Smith's masking (a function of alpha / n.v) to grazing view;
// B carries the mirror's Fresnel weight (1 - n.v)^5, to which it tends as
// r -> 0. Fitted to the integrals on a 41 x 100 grid of r in [0, 1] and n.v
// in [0.01, 1]: E1 within 0.004 and B within 0.0025 (absolute) everywhere
// on it; test_brdf.cpp checks the bound on other points and docs/brdf.md
// lists the errors.
XILIGHT_BRDF_FUNCTION vec3 gltf_ambient_specular(vec3 f0, float roughness, float n_dot_v)
{
    float r = gltf_brdf_saturate(roughness);
    float nv = gltf_brdf_saturate(n_dot_v);
    float y = nv / (nv + gltf_alpha(r));  // the denominator is at least alpha > 0
    float e1 = gltf_brdf_polynomial(y,
        gltf_brdf_polynomial(r, 0.627357211, 1.53168997, -2.54952834, 1.16875126, -0.1593236),
        gltf_brdf_polynomial(r, 2.57467875, -9.98000014, 11.4714939, -1.80054612, -3.02643783),
        gltf_brdf_polynomial(r, -7.65158485, 13.4642355, 22.7135146, -65.3214356, 37.4916286),
        gltf_brdf_polynomial(r, 9.17384641, -1.31950439, -73.6541228, 121.100619, -56.0555792),
        gltf_brdf_polynomial(r, -3.72829355, -3.51354262, 39.3534663, -45.6859773, 13.3297708));
    float b = gltf_brdf_polynomial(y,
        gltf_brdf_polynomial(r, 0.997210938, -2.87870468, 2.97196382, -1.07146865, 0.0),
        gltf_brdf_polynomial(r, 1.61047361, -7.81666342, 10.5239973, -4.41556393, 0.0),
        gltf_brdf_polynomial(r, -7.64471422, 39.8302703, -42.2955569, 12.6075398, 0.0),
        gltf_brdf_polynomial(r, 10.6812386, -42.010942, -7.34277532, 20.092185, 0.0),
        gltf_brdf_polynomial(r, -4.65051589, 12.9367559, 33.1231612, 3.60384307, 0.0));
    b = b * gltf_schlick_weight(nv);
    e1 = gltf_brdf_saturate(e1);
    b = min(gltf_brdf_saturate(b), e1);
    return mix(vec3(b), vec3(e1), f0);
}

// KHR_materials_sheen's roughness, at least 0.07 (as the Khronos sample
// viewer clamps it): below, the Charlie lobe is a spike at grazing half
// vectors that no float sample resolves. alpha = roughness^2.
XILIGHT_BRDF_FUNCTION float gltf_sheen_roughness(float sheen_roughness)
{
    return max(gltf_brdf_saturate(sheen_roughness), float(0.07));
}

XILIGHT_BRDF_FUNCTION float gltf_sheen_alpha(float sheen_roughness)
{
    float r = gltf_sheen_roughness(sheen_roughness);
    return r * r;
}

// Estevez and Kulla's fitted Lambda of the Charlie distribution ("Production
// Friendly Microfacet Sheen BRDF", 2017), its two roughness ends mixed by
// (1 - alpha)^2, as the Khronos sample viewer evaluates it.
XILIGHT_BRDF_FUNCTION float gltf_sheen_lambda_exponent(float x, float alpha)
{
    float t = (1.0 - alpha) * (1.0 - alpha);
    float a = 21.5473 + t * (25.3245 - 21.5473);
    float b = 3.82987 + t * (3.32435 - 3.82987);
    float c = 0.19823 + t * (0.16801 - 0.19823);
    float d = -1.97760 + t * (-1.27393 + 1.97760);
    float e = -4.32054 + t * (-4.85967 + 4.32054);
    return a / (1.0 + b * pow(x, c)) + d * x + e;
}

XILIGHT_BRDF_FUNCTION float gltf_sheen_lambda(float cos_theta, float alpha)
{
    if (cos_theta < 0.5) return exp(gltf_sheen_lambda_exponent(cos_theta, alpha));
    return exp(2.0 * gltf_sheen_lambda_exponent(0.5, alpha) - gltf_sheen_lambda_exponent(1.0 - cos_theta, alpha));
}

// The sheen lobe for a white sheen colour, without the cosine n.l, as the
// extension defines it with the Charlie distribution and visibility:
//   D = (2 + 1/alpha) sin(theta_h)^(1/alpha) / (2 pi),
//   V = min(1 / ((1 + Lambda(n.v) + Lambda(n.l)) 4 n.l n.v), 1),   f_sheen = D V.
// Zero when l or v is on or below the surface.
XILIGHT_BRDF_FUNCTION float gltf_sheen_lobe(float sheen_roughness, vec3 n, vec3 l, vec3 v)
{
    float n_dot_l = dot(n, l);
    float n_dot_v = dot(n, v);
    if (n_dot_l <= 0.0 || n_dot_v <= 0.0) return 0.0;
    vec3 sum = l + v;
    float sum_length_squared = dot(sum, sum);
    if (sum_length_squared <= 1e-30) return 0.0;
    vec3 h = sum / sqrt(sum_length_squared);
    // sin^2 of the half vector's angle from n, as |n x h|^2 (exact near n).
    vec3 n_cross_h = cross(n, h);
    float sin2 = dot(n_cross_h, n_cross_h);
    float alpha = gltf_sheen_alpha(sheen_roughness);
    float distribution = (2.0 + 1.0 / alpha) * pow(sin2, float(0.5) / alpha) / (2.0 * XILIGHT_BRDF_PI);
    float denominator = (1.0 + gltf_sheen_lambda(n_dot_v, alpha) + gltf_sheen_lambda(n_dot_l, alpha)) *
                        (4.0 * n_dot_l * n_dot_v);
    float inverse = 1.0 / denominator;
    float visibility = min(inverse, float(1.0));
    return distribution * visibility;
}

// Two tables of the sheen for a white sheen colour, written by
// scripts/sheen_albedo_table.py, each 25 x 25 with rows in log(roughness) from
// 0.07 to 1 and columns in sqrt(n.v) (where they change fastest), interpolated
// bilinearly; test_sheen.cpp checks them off the grid against the integrals.
//   values 0 to 624:   E(n.v), the lobe's directional albedo, integral over l
//                      of D V (n.l), clamped to 1;
//   values 625 to 1249: M(n.v), the integral over l of max(E(n.v), E(n.l))
//                      (n.l) / pi: what albedo scaling takes from a Lambertian
//                      layer below in a uniform environment.
// In C++ they are this array; in GLSL a uniform buffer that the renderer
// fills from it (material.glsl's gltf_sheen_table_value, set 1 binding 2): a
// constant array of 1250 values makes Mesa's lavapipe spend minutes compiling
// the forward shader. The values are one file.
#ifdef __cplusplus
constexpr float gltf_sheen_tables[1250] = {
#include "sheen_albedo_table.glsl"
};
XILIGHT_BRDF_FUNCTION float gltf_sheen_table_value(int k)
{
    return gltf_sheen_tables[k];
}
#else
float gltf_sheen_table_value(int k);  // material.glsl
#endif

// Table `first` (0: E, 625: M) at the sheen's roughness and n.v.
XILIGHT_BRDF_FUNCTION float gltf_sheen_table(int first, float sheen_roughness, float n_dot_v)
{
    float row = log(gltf_sheen_roughness(sheen_roughness) / float(0.07)) / log(float(1.0 / 0.07)) * 24.0;
    float column = sqrt(gltf_brdf_saturate(n_dot_v)) * 24.0;
    int i = min(int(row), 23);
    int j = min(int(column), 23);
    float s = column - float(j);
    float t = row - float(i);
    int k = first + i * 25 + j;
    float below = mix(gltf_sheen_table_value(k), gltf_sheen_table_value(k + 1), s);
    float above = mix(gltf_sheen_table_value(k + 25), gltf_sheen_table_value(k + 26), s);
    return mix(below, above, t);
}

// The sheen lobe's directional albedo E(n.v) for a white sheen colour.
XILIGHT_BRDF_FUNCTION float gltf_sheen_albedo(float sheen_roughness, float n_dot_v)
{
    return gltf_sheen_table(0, sheen_roughness, n_dot_v);
}

// The largest of a colour's channels: how much of the layer below the sheen hides.
XILIGHT_BRDF_FUNCTION float gltf_max3(vec3 c)
{
    return max(c.x, max(c.y, c.z));
}

// KHR_materials_sheen over the material's BRDF value f, as the extension
// layers it by albedo scaling:
//   f_sheened = f min(1 - max3(c) E(n.v), 1 - max3(c) E(n.l)) + c f_sheen.
// A black sheen colour returns f exactly.
XILIGHT_BRDF_FUNCTION vec3 gltf_sheen_over(vec3 f, vec3 sheen_color, float sheen_roughness, vec3 n, vec3 l, vec3 v)
{
    float strength = gltf_max3(sheen_color);
    if (strength <= 0.0) return f;
    float scaling = min(1.0 - strength * gltf_sheen_albedo(sheen_roughness, dot(n, v)),
                        1.0 - strength * gltf_sheen_albedo(sheen_roughness, dot(n, l)));
    return f * scaling + sheen_color * gltf_sheen_lobe(sheen_roughness, n, l, v);
}

// The sheen in a uniform environment: a Lambertian layer below keeps this
// share of what it reflects towards v, 1 - max3(c) M(n.v) (gltf_sheen_over
// integrated over l, since min(1 - sE(v), 1 - sE(l)) = 1 - s max(E(v), E(l))),
// and the sheen adds its colour times its albedo E(n.v).
XILIGHT_BRDF_FUNCTION float gltf_sheen_ambient_weight(vec3 sheen_color, float sheen_roughness, float n_dot_v)
{
    return 1.0 - gltf_max3(sheen_color) * gltf_sheen_table(625, sheen_roughness, n_dot_v);
}

#endif  // XILIGHT_BRDF_GLSL
