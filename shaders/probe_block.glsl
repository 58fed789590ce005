// The probes' uniform block (std140): what the indirect light's passes, the
// forward pass's upsampling of it and the probe view read about the probe
// grid, written once for GLSL and C++: shaders/probe_grid.glsl wraps the
// members in the uniform block `probe_grid`, engine/render/frame/probe_uniforms.hpp
// in the struct ProbeUniforms (with GLM's types), each defining
// PROBE_BLOCK_BEGIN and PROBE_BLOCK_END first. A frame without probes has no
// such block. Every member is a vec4 or uvec4, so std140 and C++ lay them out
// alike (tests/unit/render/test_uniform_layout.cpp checks every offset).
#ifndef XILIGHT_PROBE_BLOCK_GLSL
#define XILIGHT_PROBE_BLOCK_GLSL
PROBE_BLOCK_BEGIN
    vec4 sky;          // rgb: the radiance rays that leave the scene see
    vec4 origin;       // xyz: the first probe's grid position; w: 0
    vec4 spacing;      // xyz: between probes; w: how far shading points are moved off their surface
    uvec4 counts;      // xyz: probes per axis; w: rays per probe
    uvec4 atlas;       // x: tile columns; y: interior texels per side of a tile; z: 0; w: probes
    vec4 atlas_size;   // xy: the irradiance atlas in texels; zw: 0
    vec4 convergence;  // x: tolerance; y: most updates a still frame runs; zw: 0
    vec4 image_size;   // xy: the frame's image, which the gathered light is upsampled to; zw: 0
PROBE_BLOCK_END
#endif
