#version 460
// The forward lighting pass: linear radiance. Lambertian materials reflect
// albedo / pi times the irradiance; others the glTF metallic-roughness BRDF
// (brdf.glsl) towards each light, and their ambient light through its
// diffuse and split-sum specular parts. TECHNIQUE is set when compiling
// (shaders/variants.txt), to one of:
//   TECHNIQUE_PHONG: constant ambient + unshadowed direct light (thesis Fig. 4.2)
//   TECHNIQUE_HARD:  plus the binary shadow-map test (Fig. 4.3)
//   TECHNIQUE_SEED:  the thesis's model, eq. 3.15 and 3.16: for a point in
//            shadow, xi = the fraction of N points on a hemisphere of radius r
//            around it that the shadow map sees lit; xi scales ambient and diffuse.
//   TECHNIQUE_SOFT:  the light's visibility from each point, 0 to 1: shadow maps
//            from points spread over an area light's emitter, each filtered,
//            weighted by what their part of the emitter brings (shadow_test.glsl,
//            light_visibility); punctual lights get one filtered map. It scales
//            the exact unoccluded irradiance.
//   TECHNIQUE_PCF:   hard's test over a k x k block of texels (--pcf-size), averaged
//   TECHNIQUE_PCSS:  percentage-closer soft shadows: PCF as wide as the penumbra
//            that the light's size and the blockers' depth give
// Every light of the frame adds its own term, shadowed by its own maps. With
// seed, each light's xi scales its diffuse term, and the ambient is scaled by
// the lights' xi averaged with their unshadowed irradiance as weights (with
// one light, exactly eq. 3.16).
// PROBES 1: the ambient term is the indirect irradiance the probe grid
// computed from the scene, gathered at a reduced resolution
// (shaders/indirect_upsample.glsl); 0: the constant frame.ambient.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#define TECHNIQUE_PHONG 0
#define TECHNIQUE_HARD 1
#define TECHNIQUE_SEED 2
#define TECHNIQUE_SOFT 3
#define TECHNIQUE_PCF 4
#define TECHNIQUE_PCSS 5
#ifndef TECHNIQUE
#error "TECHNIQUE is one of the TECHNIQUE_ names above (shaders/variants.txt sets it)"
#endif
#include "frame.glsl"
#include "irradiance.glsl"
#include "brdf.glsl"
#include "material.glsl"
#if TECHNIQUE != TECHNIQUE_PHONG
#include "shadow_test.glsl"
#endif
#if PROBES
#include "indirect_upsample.glsl"
#endif

layout(constant_id = 0) const bool has_specular = false;  // only scenes with glossy materials pay for it

#if TECHNIQUE == TECHNIQUE_SEED
layout(set = 0, binding = BINDING_HEMISPHERE, std430) readonly buffer Hemisphere { vec4 directions[]; } hemisphere;

// Duff et al. 2017: an orthonormal basis around n without branches on its axis.
mat3 tangent_frame(vec3 n) {
    float s = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (s + n.z);
    float b = n.x * n.y * a;
    return mat3(vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x), vec3(b, s + n.y * n.y * a, -n.y), n);
}

// Eq. 3.15: the fraction of hemisphere points around p that `light` lights.
float xi(int light, vec3 p, vec3 n) {
    mat3 frame_n = tangent_frame(n);
    int count = int(frame.seed.y);
    float lit = 0.0;
    for (int i = 0; i < count; ++i) {
        vec3 s = p + frame.seed.x * (frame_n * hemisphere.directions[i].xyz);
        lit += visibility(light, 0, s, 1.0);
    }
    return lit / float(count);
}
#endif

layout(location = 0) centroid in vec4 world_position;  // w: 1, as forward.vert says why
layout(location = 1) centroid in vec3 world_normal;
layout(location = 2) centroid in vec2 world_uv0;
layout(location = 3) centroid in vec2 world_uv1;
layout(location = 4) centroid in vec4 vertex_color;
layout(location = 5) centroid in vec4 world_tangent;
layout(location = 0) out vec4 radiance;

void main() {
    vec3 p = world_position.xyz / world_position.w;
    vec3 geometric_n = normalize(world_normal);
    if (!gl_FrontFacing) geometric_n = -geometric_n;  // only double-sided materials reach here from behind
    Surface surface = surface_at(p, geometric_n, world_uv0, world_uv1, vertex_color, world_tangent);
    if (material.alpha.y == ALPHA_MASK && surface.alpha < material.alpha.x) discard;
    float alpha = material.alpha.y == ALPHA_BLEND ? surface.alpha : 1.0;
    if (material.flags.w != 0) {  // KHR_materials_unlit: the colour is what the camera sees
        radiance = vec4(surface.base_color, alpha);
        return;
    }
    // Shadows and irradiance use the geometric normal: a normal texture
    // bends the reflection, not the surface the maps and probes saw.
    vec3 n = geometric_n;
    vec3 v = towards_viewer(p);
    bool glossy = has_specular && !surface.lambertian;
    float clearcoat = surface.clearcoat, clearcoat_roughness = surface.clearcoat_roughness;
    vec3 dielectric_f0 = surface.dielectric_f0;  // KHR_materials_ior and _specular
    float specular_factor = surface.specular_factor;
    vec3 sheen_color = surface.sheen_color;
    float sheen_roughness = surface.sheen_roughness;
    vec3 albedo = glossy ? gltf_diffuse_color(surface.base_color, surface.metallic) : surface.base_color;
#if PROBES
    vec3 ambient_irradiance = indirect_irradiance(p, n, gl_FragCoord.xy);
#else
    vec3 ambient_irradiance = frame.ambient.rgb;  // i_a, eq. 3.13
#endif
    vec3 ambient = albedo / PI * ambient_irradiance;
    if (glossy) {  // the lobe reflecting a uniform environment of the irradiance's radiance
        vec3 f0 = gltf_f0_of(surface.base_color, surface.metallic, dielectric_f0);
        float n_dot_v = max(dot(surface.normal, v), 0.0);
        // The weight first: 1 for glTF's default specular leaves the product's rounding as it was.
        ambient += gltf_ambient_specular(f0, surface.roughness, n_dot_v) *
                   gltf_specular_weight(specular_factor, surface.metallic) * ambient_irradiance / PI;
        if (sheen_color != vec3(0.0)) {
            ambient = ambient * gltf_sheen_ambient_weight(sheen_color, sheen_roughness, n_dot_v) +
                      sheen_color * gltf_sheen_albedo(sheen_roughness, n_dot_v) * ambient_irradiance / PI;
        }
        if (clearcoat > 0.0) {
            float coat_n_dot_v = max(dot(surface.clearcoat_normal, v), 0.0);
            ambient = ambient * gltf_clearcoat_ambient_weight(clearcoat, coat_n_dot_v) +
                      clearcoat * gltf_ambient_specular(vec3(0.04), clearcoat_roughness, coat_n_dot_v) *
                          ambient_irradiance / PI;
        }
    }
    ambient *= surface.occlusion;
    vec3 direct = vec3(0.0);
#if TECHNIQUE == TECHNIQUE_SEED
    float ambient_weight = 0.0, ambient_lit = 0.0;  // the lights' xi, weighted by their irradiance
#endif
    for (int light = 0; light < frame.counts.x; ++light) {
        vec3 e = direct_irradiance(light, p, n);
        if (e == vec3(0.0)) continue;
        vec3 diffuse = albedo / PI * e;  // i_d, eq. 3.10
        vec3 specular = vec3(0.0);
        if (glossy) {  // the whole BRDF at the shading normal, minus the diffuse part counted above
            vec3 l = light_vector(light, p);
            float n_dot_l = dot(n, l);
            vec3 f = gltf_specular_brdf(surface.base_color, surface.metallic, surface.roughness, dielectric_f0,
                                        specular_factor, surface.normal, l, v);
            f = gltf_sheen_over(f, sheen_color, sheen_roughness, surface.normal, l, v);  // the sheen under the coat
            vec3 reflected = vec3(0.0);
            if (n_dot_l > 0.0) {
                vec3 per_cosine = e / n_dot_l;
                reflected = f * per_cosine * max(dot(surface.normal, l), 0.0);
                // The coat over it, about its own normal, with that normal's cosine.
                vec4 coat = gltf_clearcoat_lobe(clearcoat, clearcoat_roughness, surface.clearcoat_normal, l, v);
                if (coat.w > 0.0) {
                    reflected = reflected * (1.0 - coat.w) +
                                coat.rgb * coat.w * per_cosine * max(dot(surface.clearcoat_normal, l), 0.0);
                }
            }
            specular = reflected - diffuse;
        }
#if TECHNIQUE == TECHNIQUE_PHONG
        direct += diffuse + specular;
#elif TECHNIQUE == TECHNIQUE_SOFT
        direct += light_visibility(light, p, n) * (diffuse + specular);
#elif TECHNIQUE == TECHNIQUE_PCF
        direct += pcf_visibility(light, p, n, int(frame.seed.z)) * (diffuse + specular);
#elif TECHNIQUE == TECHNIQUE_PCSS
        direct += pcss_visibility(light, p, n) * (diffuse + specular);
#else
        bool lit = surface_visibility(light, p, n) > 0.5;
#if TECHNIQUE == TECHNIQUE_HARD
        if (lit) direct += diffuse + specular;
#else
        // Behind a wall seen from behind, the hemisphere's points beyond the
        // wall would see the light through it (a room lit from outside).
        float fraction = lit ? 1.0 : shadowed_from_behind(light, p, n) ? 0.0 : xi(light, p, n);
        direct += max(fraction * diffuse + specular, vec3(0.0));  // eq. 3.16 (glossy: specular may be < 0)
        float weight = dot(e, vec3(0.2126, 0.7152, 0.0722));
        ambient_weight += weight;
        ambient_lit += weight * fraction;
#endif
#endif
    }
#if TECHNIQUE == TECHNIQUE_SEED
    if (ambient_weight > 0.0) ambient *= ambient_lit / ambient_weight;
#endif
    vec3 color = ambient + direct;
    radiance = vec4(color + surface.emission, alpha);
}
