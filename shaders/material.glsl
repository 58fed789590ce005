// The glTF material of the surface the forward pass shades: its factors and
// textures, one descriptor set per material (set 1; the C++ twin is
// engine/render/material_set.hpp), read at a point into a Surface.
#include "bindings.glsl"
#define MATERIAL_BLOCK_BEGIN layout(set = MATERIAL_SET, binding = BINDING_MATERIAL_BLOCK, std140) uniform MaterialBlock {
#define MATERIAL_BLOCK_END } material;
#include "material_block.glsl"

// Specialization constants: a scene without textures or vertex colours
// compiles their reads away, so its surfaces interpolate and sample nothing
// more than the thesis's Lambertian ones (engine/render/pipelines.cpp).
layout(constant_id = 1) const bool has_textures = true;       // some material has a texture
layout(constant_id = 2) const bool has_vertex_colors = true;  // some vertex has a colour other than white

// Absent textures are bound to a 1x1 texel that the flags keep unread.
layout(set = MATERIAL_SET, binding = BINDING_MATERIAL_TEXTURES) uniform sampler2D material_textures[TEXTURE_SLOTS];

// brdf.glsl's gltf_sheen_tables, four to a vec4 (1250 values, 313 vec4s).
// Bound to every material; filled when the scene has a sheen and read only
// for a material with one (engine/render/material_set.cpp).
layout(set = MATERIAL_SET, binding = BINDING_MATERIAL_SHEEN_TABLES, std140) uniform SheenTables {
    vec4 values[313];
} sheen_tables;

float gltf_sheen_table_value(int k) { return sheen_tables.values[k >> 2][k & 3]; }

struct Surface {
    vec3 base_color;  // linear, times the vertex colour
    float alpha;
    float metallic;
    float roughness;
    float clearcoat;            // KHR_materials_clearcoat's strength, 0: no coat
    float clearcoat_roughness;
    vec3 clearcoat_normal;      // unit, towards the viewer's side: the geometry's unless its texture bends it
    vec3 sheen_color;           // KHR_materials_sheen's colour, black: no sheen
    float sheen_roughness;
    vec3 dielectric_f0;         // KHR_materials_ior and _specular: 0.04 by default
    float specular_factor;
    vec3 emission;
    float occlusion;  // of the ambient and indirect light, 1: none
    vec3 normal;      // shading normal, unit, towards the viewer's side
    bool lambertian;  // no specular lobe: albedo / pi
};

bool has_texture(int t) { return has_textures && (material.flags.x & (1 << t)) != 0; }

vec2 texture_uv(int t, vec2 uv0, vec2 uv1) {
    vec3 uv = vec3((material.flags.y & (1 << t)) != 0 ? uv1 : uv0, 1.0);
    return vec2(dot(material.transform[2 * t].xyz, uv), dot(material.transform[2 * t + 1].xyz, uv));
}

// Texture t at the point, or white where the material has none.
vec4 texel_or_white(int t, vec2 uv0, vec2 uv1) {
    return has_texture(t) ? texture(material_textures[t], texture_uv(t, uv0, uv1)) : vec4(1.0);
}

// Tangent space of the normal texture. With TANGENT: Gram-Schmidt against
// n, the bitangent from its sign. Without: the cotangent frame of the
// position and texture coordinates' screen-space derivatives (Schuler 2013),
// its bitangent the direction in which the image's v decreases (glTF's +Y).
mat3 tangent_space(vec3 n, vec3 p, vec2 uv, vec4 tangent) {
    if (tangent.w != 0.0) {
        vec3 t = normalize(tangent.xyz - n * dot(n, tangent.xyz));
        return mat3(t, cross(n, t) * tangent.w, n);
    }
    vec3 dp_dx = dFdx(p), dp_dy = dFdy(p);
    vec2 duv_dx = dFdx(uv), duv_dy = dFdy(uv);
    vec3 dy_perp = cross(dp_dy, n), dx_perp = cross(n, dp_dx);
    vec3 along_u = dy_perp * duv_dx.x + dx_perp * duv_dy.x;
    vec3 along_v = dy_perp * duv_dx.y + dx_perp * duv_dy.y;
    if (dot(along_u, along_u) < 1e-20) return mat3(vec3(0.0), vec3(0.0), n);  // uv constant here: no bump
    vec3 t = normalize(along_u - n * dot(n, along_u));
    vec3 b = cross(n, t);
    return mat3(t, dot(b, along_v) < 0.0 ? b : -b, n);
}

// n bent by normal texture t, its XY times `scale`; n where the texture's normal is zero.
vec3 bent_normal(int t, float scale, vec3 n, vec3 p, vec2 uv0, vec2 uv1, vec4 tangent) {
    vec2 uv = texture_uv(t, uv0, uv1);
    vec3 texel = texture(material_textures[t], uv).xyz * 2.0 - 1.0;
    mat3 frame = tangent_space(n, p, uv, tangent);
    vec3 bent = frame * vec3(texel.xy * scale, texel.z);
    return dot(bent, bent) > 1e-12 ? normalize(bent) : n;
}

Surface surface_at(vec3 p, vec3 n, vec2 uv0, vec2 uv1, vec4 color, vec4 tangent) {
    Surface s;
    vec4 base = has_vertex_colors ? material.base_color * color : material.base_color;
    if (has_texture(TEXTURE_BASE_COLOR)) {
        base *= texture(material_textures[TEXTURE_BASE_COLOR], texture_uv(TEXTURE_BASE_COLOR, uv0, uv1));
    }
    s.base_color = base.rgb;
    s.alpha = base.a;
    s.metallic = material.factors.x;
    s.roughness = material.factors.y;
    if (has_texture(TEXTURE_METALLIC_ROUGHNESS)) {  // glTF: roughness in G, metalness in B
        vec4 mr = texture(material_textures[TEXTURE_METALLIC_ROUGHNESS], texture_uv(TEXTURE_METALLIC_ROUGHNESS, uv0, uv1));
        s.roughness *= mr.g;
        s.metallic *= mr.b;
    }
    // The extensions' textures multiply their factors (white where absent).
    s.clearcoat = material.clearcoat.x * texel_or_white(TEXTURE_CLEARCOAT, uv0, uv1).r;  // KHR_materials_clearcoat
    s.clearcoat_roughness = material.clearcoat.y * texel_or_white(TEXTURE_CLEARCOAT_ROUGHNESS, uv0, uv1).g;
    s.sheen_color = material.sheen.rgb * texel_or_white(TEXTURE_SHEEN_COLOR, uv0, uv1).rgb;  // KHR_materials_sheen
    s.sheen_roughness = material.sheen.a * texel_or_white(TEXTURE_SHEEN_ROUGHNESS, uv0, uv1).a;
    s.specular_factor = material.specular.a * texel_or_white(TEXTURE_SPECULAR, uv0, uv1).a;  // KHR_materials_specular
    // The extension's order: the block's f0 (unclamped) times the texture, then the clamp.
    s.dielectric_f0 = min(material.specular.rgb * texel_or_white(TEXTURE_SPECULAR_COLOR, uv0, uv1).rgb, vec3(1.0));
    s.emission = material.emission.rgb;
    if (has_texture(TEXTURE_EMISSIVE)) {
        s.emission *= texture(material_textures[TEXTURE_EMISSIVE], texture_uv(TEXTURE_EMISSIVE, uv0, uv1)).rgb;
    }
    s.occlusion = 1.0;
    if (has_texture(TEXTURE_OCCLUSION)) {
        float ao = texture(material_textures[TEXTURE_OCCLUSION], texture_uv(TEXTURE_OCCLUSION, uv0, uv1)).r;
        s.occlusion = 1.0 + material.factors.w * (ao - 1.0);
    }
    s.normal = has_texture(TEXTURE_NORMAL) ? bent_normal(TEXTURE_NORMAL, material.factors.z, n, p, uv0, uv1, tangent) : n;
    // The extension: without its own texture the coat is not bent by the base's.
    s.clearcoat_normal = has_texture(TEXTURE_CLEARCOAT_NORMAL)
                             ? bent_normal(TEXTURE_CLEARCOAT_NORMAL, material.clearcoat.z, n, p, uv0, uv1, tangent)
                             : n;
    s.lambertian = material.flags.z != 0;
    return s;
}
