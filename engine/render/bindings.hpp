// The descriptor bindings of the frame's passes, by name for C++. The numbers
// are shaders/bindings.glsl's, which the shaders include too: the passes
// declare each use with its binding, the graph builds the descriptor sets
// from those declarations, and both sides read the same list.
#pragma once

#include "bindings.glsl"

#include <cstdint>

namespace xilight::render::binding {

inline constexpr std::uint32_t frame = BINDING_FRAME;
inline constexpr std::uint32_t shadow = BINDING_SHADOW;
inline constexpr std::uint32_t hemisphere = BINDING_HEMISPHERE;
inline constexpr std::uint32_t probe_data = BINDING_PROBE_DATA;
inline constexpr std::uint32_t probe_irradiance = BINDING_PROBE_IRRADIANCE;
inline constexpr std::uint32_t bvh_nodes = BINDING_BVH_NODES;
inline constexpr std::uint32_t probe_hits = BINDING_PROBE_HITS;
inline constexpr std::uint32_t probe_radiance = BINDING_PROBE_RADIANCE;
inline constexpr std::uint32_t gi_status = BINDING_GI_STATUS;
inline constexpr std::uint32_t probe_irradiance_out = BINDING_PROBE_IRRADIANCE_OUT;
inline constexpr std::uint32_t probe_blend_terms = BINDING_PROBE_BLEND_TERMS;
inline constexpr std::uint32_t probe_direct = BINDING_PROBE_DIRECT;
inline constexpr std::uint32_t probe_hit_weights = BINDING_PROBE_HIT_WEIGHTS;
inline constexpr std::uint32_t surface_position = BINDING_SURFACE_POSITION;
inline constexpr std::uint32_t surface_normal = BINDING_SURFACE_NORMAL;
inline constexpr std::uint32_t gathered_irradiance = BINDING_GATHERED_IRRADIANCE;
inline constexpr std::uint32_t gathered_plane = BINDING_GATHERED_PLANE;
inline constexpr std::uint32_t probe_irradiance_change = BINDING_PROBE_IRRADIANCE_CHANGE;
inline constexpr std::uint32_t bvh_triangles = BINDING_BVH_TRIANGLES;
inline constexpr std::uint32_t bvh_trees = BINDING_BVH_TREES;
inline constexpr std::uint32_t probe_uniforms = BINDING_PROBE_UNIFORMS;

inline constexpr std::uint32_t combine_front_faces = BINDING_COMBINE_FRONT_FACES;
inline constexpr std::uint32_t combine_back_faces = BINDING_COMBINE_BACK_FACES;
inline constexpr std::uint32_t combine_output = BINDING_COMBINE_OUTPUT;

// Set 1 (MaterialSet).
inline constexpr std::uint32_t material_textures = BINDING_MATERIAL_TEXTURES;
inline constexpr std::uint32_t material_block = BINDING_MATERIAL_BLOCK;
inline constexpr std::uint32_t material_sheen_tables = BINDING_MATERIAL_SHEEN_TABLES;

}  // namespace xilight::render::binding
