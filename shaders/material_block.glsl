// A glTF material's factors as the forward pass reads them (std140), written
// once for GLSL and C++: shaders/material.glsl wraps the members in the
// uniform block `material`, engine/render/material_set.hpp in the struct
// MaterialBlock (GLM's types), each defining MATERIAL_BLOCK_BEGIN and
// MATERIAL_BLOCK_END first. Every member is a 16-byte vector or an array of
// them, so std140 and C++ lay them out alike
// (tests/unit/render/test_uniform_layout.cpp checks every offset).
#ifndef XILIGHT_MATERIAL_BLOCK_GLSL
#define XILIGHT_MATERIAL_BLOCK_GLSL
#define TEXTURE_BASE_COLOR 0
#define TEXTURE_METALLIC_ROUGHNESS 1
#define TEXTURE_NORMAL 2
#define TEXTURE_OCCLUSION 3
#define TEXTURE_EMISSIVE 4
#define TEXTURE_CLEARCOAT 5
#define TEXTURE_CLEARCOAT_ROUGHNESS 6
#define TEXTURE_SHEEN_COLOR 7
#define TEXTURE_SHEEN_ROUGHNESS 8
#define TEXTURE_SPECULAR 9
#define TEXTURE_SPECULAR_COLOR 10
#define TEXTURE_CLEARCOAT_NORMAL 11
#define TEXTURE_SLOTS 12  // scene::Material::texture_slots(), in this order
#define ALPHA_OPAQUE 0
#define ALPHA_MASK 1
#define ALPHA_BLEND 2

MATERIAL_BLOCK_BEGIN
    vec4 base_color;    // rgba factor (linear)
    vec4 emission;      // rgb radiance factor
    vec4 factors;       // x metallic, y roughness, z normal scale, w occlusion strength
    vec4 alpha;         // x cutoff (MASK); y ALPHA_* mode; z 1 if double-sided
    ivec4 flags;        // x bit t: texture t is present; y bit t: it reads TEXCOORD_1; z 1: Lambertian; w 1: unlit
    vec4 clearcoat;     // x KHR_materials_clearcoat's factor (0: no coat), y its roughness, z its normal texture's scale
    vec4 specular;      // rgb a dielectric's f0 (KHR_materials_ior, _specular; 0.04 by default), a specularFactor
    vec4 sheen;         // rgb KHR_materials_sheen's colour (black: none), a its roughness
    vec4 transform[2 * TEXTURE_SLOTS]; // texture t: rows 2t, 2t+1 of its KHR_texture_transform (uv' = M (uv, 1))
MATERIAL_BLOCK_END

#endif
