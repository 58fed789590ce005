// The probes' uniforms as the uniform block `probe_grid`: probe_block.glsl's
// members (C++: engine/render/frame/probe_uniforms.hpp).
#ifndef XILIGHT_PROBE_GRID_GLSL
#define XILIGHT_PROBE_GRID_GLSL
#include "bindings.glsl"
#define PROBE_BLOCK_BEGIN layout(set = 0, binding = BINDING_PROBE_UNIFORMS, std140) uniform ProbeGrid {
#define PROBE_BLOCK_END } probe_grid;
#include "probe_block.glsl"
#endif
