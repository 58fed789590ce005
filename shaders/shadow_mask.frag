#version 460
// The shadow passes' fragments of alphaMode MASK materials: where the
// forward pass cuts a hole (alpha below the cutoff), no shadow is cast.
#extension GL_GOOGLE_include_directive : require
#include "material.glsl"

layout(location = 0) in vec2 mask_uv0;
layout(location = 1) in vec2 mask_uv1;
layout(location = 2) in float mask_alpha;

void main() {
    float alpha = material.base_color.a * (has_vertex_colors ? mask_alpha : 1.0);
    if (has_texture(TEXTURE_BASE_COLOR)) {
        alpha *= texture(material_textures[TEXTURE_BASE_COLOR], texture_uv(TEXTURE_BASE_COLOR, mask_uv0, mask_uv1)).a;
    }
    if (alpha < material.alpha.x) discard;
}
