// Where each probe's octahedral tile lies in an atlas image: tiles of
// `interior` x `interior` texels inside a one-texel border, probe i at column
// i % columns and row i / columns. One source for GLSL (probe_layout.glsl)
// and C++ (engine/gi/probe_atlas.hpp includes it inside a namespace that uses
// glm), in the subset both read (brdf.glsl's header says which).
#ifndef XILIGHT_PROBE_ATLAS_GLSL
#define XILIGHT_PROBE_ATLAS_GLSL

// Empty in GLSL; probe_atlas.hpp makes it `inline`.
#ifndef XILIGHT_PROBE_ATLAS_FUNCTION
#define XILIGHT_PROBE_ATLAS_FUNCTION
#endif

// The atlas texel where probe `probe`'s tile starts: its border's top left.
XILIGHT_PROBE_ATLAS_FUNCTION uvec2 probe_tile_origin(uint probe, uint columns, uint interior) {
    return uvec2(probe % columns, probe / columns) * (interior + 2u);
}

#endif
