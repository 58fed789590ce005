// The descriptor bindings of the frame's passes, as the shaders declare them
// (layout(binding = ...) in shaders/*.glsl, *.comp, *.frag). The passes
// declare each use with its binding, and the graph builds the descriptor
// sets from those declarations; the two sides must agree.
#pragma once

#include <cstdint>

namespace xilight::render::binding {

inline constexpr std::uint32_t frame = 0;           // frame.glsl: the frame's uniforms, every pass
inline constexpr std::uint32_t shadow = 1;          // shadow_test.glsl: the combined shadow texture
inline constexpr std::uint32_t hemisphere = 2;      // forward.frag (seed): the hemisphere directions
inline constexpr std::uint32_t probe_data = 3;      // probes.glsl: probe positions and whether each is on
inline constexpr std::uint32_t probe_irradiance = 4;  // probes.glsl: the irradiance atlas, sampled
inline constexpr std::uint32_t bvh_nodes = 5;       // bvh.glsl: the probe cells' BVHs (gi/cell_bvhs.hpp)
inline constexpr std::uint32_t probe_hits = 6;      // gi_hits.glsl: what each probe ray hit
inline constexpr std::uint32_t probe_radiance = 7;  // gi_relight.comp writes, gi_blend.comp reads
inline constexpr std::uint32_t gi_status = 8;       // gi_check.comp, gi_blend.comp: convergence and dispatch sizes
inline constexpr std::uint32_t probe_irradiance_out = 9;  // gi_blend.comp: the irradiance atlas, written
inline constexpr std::uint32_t probe_blend_terms = 10;    // gi_blend.comp: which rays each texel sums (gi/probe_blend.hpp)
inline constexpr std::uint32_t probe_direct = 11;   // gi_direct.comp writes, gi_relight.comp reads
inline constexpr std::uint32_t probe_hit_weights = 12;  // gi_relight.comp: the probes around each hit
inline constexpr std::uint32_t surface_position = 13;    // gi_gather.comp: what gi_surface.frag drew
inline constexpr std::uint32_t surface_normal = 14;
inline constexpr std::uint32_t gathered_irradiance = 15;  // gi_gather.comp writes, indirect_upsample.glsl reads
inline constexpr std::uint32_t gathered_plane = 16;
inline constexpr std::uint32_t probe_irradiance_change = 17;  // gi_blend.comp writes, gi_extrapolate.comp reads
inline constexpr std::uint32_t bvh_triangles = 18;  // bvh.glsl: their triangles
inline constexpr std::uint32_t bvh_trees = 19;      // bvh.glsl: where each cell's tree starts and ends

// combine.comp has its own numbering after the frame's uniforms.
inline constexpr std::uint32_t combine_front_faces = 1;
inline constexpr std::uint32_t combine_back_faces = 2;
inline constexpr std::uint32_t combine_output = 3;

}  // namespace xilight::render::binding
