// The descriptor bindings of the frame's passes: the one list of them. The
// shaders include this file, and so does C++ (engine/render/bindings.hpp,
// engine/render/material_set.cpp); plain #defines, which both preprocessors read.
#ifndef XILIGHT_BINDINGS_GLSL
#define XILIGHT_BINDINGS_GLSL

// Set 0, the graph's set of each pass: the passes declare each use with its binding.
#define BINDING_FRAME 0                     // frame.glsl: the frame's uniforms, every pass
#define BINDING_SHADOW 1                    // shadow_test.glsl: the combined shadow texture
#define BINDING_HEMISPHERE 2                // forward.frag (seed): the hemisphere directions
#define BINDING_PROBE_DATA 3                // probe_layout.glsl: probe positions and whether each is on
#define BINDING_PROBE_IRRADIANCE 4          // probes.glsl: the irradiance atlas, sampled
#define BINDING_BVH_NODES 5                 // bvh.glsl: the probe cells' BVHs (gi/cell_bvhs.hpp)
#define BINDING_PROBE_HITS 6                // gi_hits.glsl: what each probe ray hit
#define BINDING_PROBE_RADIANCE 7            // gi_relight.comp writes, gi_blend.comp reads
#define BINDING_GI_STATUS 8                 // gi_status.glsl: convergence and dispatch sizes
#define BINDING_PROBE_IRRADIANCE_OUT 9      // gi_blend.comp, gi_extrapolate.comp: the irradiance atlas, written
#define BINDING_PROBE_BLEND_TERMS 10        // gi_blend.comp: which rays each texel sums (gi/probe_blend.hpp)
#define BINDING_PROBE_DIRECT 11             // gi_direct.comp writes, gi_relight.comp reads
#define BINDING_PROBE_HIT_WEIGHTS 12        // gi_relight.comp: the probes around each hit
#define BINDING_SURFACE_POSITION 13         // gi_gather.comp: what gi_surface.frag drew
#define BINDING_SURFACE_NORMAL 14
#define BINDING_GATHERED_IRRADIANCE 15      // gi_gather.comp writes, indirect_upsample.glsl reads
#define BINDING_GATHERED_PLANE 16
#define BINDING_PROBE_IRRADIANCE_CHANGE 17  // gi_blend.comp writes, gi_extrapolate.comp reads
#define BINDING_BVH_TRIANGLES 18            // bvh.glsl: their triangles
#define BINDING_BVH_TREES 19                // bvh.glsl: where each cell's tree starts and ends
#define BINDING_PROBE_UNIFORMS 20           // probe_grid.glsl: the probes' uniform block

// combine.comp numbers its own after the frame's uniforms.
#define BINDING_COMBINE_FRONT_FACES 1
#define BINDING_COMBINE_BACK_FACES 2
#define BINDING_COMBINE_OUTPUT 3

// Set 1, a draw's material (material.glsl; render::MaterialSet).
#define MATERIAL_SET 1
#define BINDING_MATERIAL_TEXTURES 0     // one combined image sampler per texture slot
#define BINDING_MATERIAL_BLOCK 1        // MaterialBlock
#define BINDING_MATERIAL_SHEEN_TABLES 2 // the sheen's albedo tables

#endif
