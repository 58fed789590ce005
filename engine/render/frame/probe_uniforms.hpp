// The probes' uniform block for C++: shaders/probe_block.glsl's members as
// the struct ProbeUniforms, and how the renderer fills it from its probe
// volume. ProbeGi owns the block: a buffer of its own in the frame's graph,
// which the passes that read the probes bind.
#pragma once

#include "render/settings.hpp"

#include <glm/glm.hpp>

namespace xilight::render {

namespace shader_blocks {
using namespace glm;
#define PROBE_BLOCK_BEGIN struct ProbeUniforms {
#define PROBE_BLOCK_END };
#include "probe_block.glsl"
#undef PROBE_BLOCK_BEGIN
#undef PROBE_BLOCK_END
}  // namespace shader_blocks

using ProbeUniforms = shader_blocks::ProbeUniforms;
static_assert(sizeof(ProbeUniforms) == 8 * 16);

class ProbeVolume;

// The block for `probes` as `settings` render them (the sky, the tolerance, the image size).
ProbeUniforms make_probe_uniforms(const ProbeVolume& probes, const RenderSettings& settings);

}  // namespace xilight::render
