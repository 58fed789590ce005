// The frame's uniforms for C++: shaders/frame_block.glsl's struct, and how the renderer fills it.
#pragma once

#include "render/light_view.hpp"
#include "render/settings.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <optional>
#include <span>

namespace xilight::render {

// shaders/frame_block.glsl, the frame's uniform block, compiled as C++ with
// GLM's types (its members are the shaders' own lines).
namespace shader_blocks {
using namespace glm;
#define FRAME_BLOCK_BEGIN struct FrameUniforms {
#define FRAME_BLOCK_END };
#include "frame_block.glsl"
#undef FRAME_BLOCK_BEGIN
#undef FRAME_BLOCK_END
}  // namespace shader_blocks

using FrameUniforms = shader_blocks::FrameUniforms;
using LightUniforms = shader_blocks::Light;

// The frame's capacity for lights: a scene's lights beyond max_lights are
// left out with a note, and its area lights together may have at most
// max_emitter_triangles triangles.
inline constexpr int max_lights = MAX_LIGHTS;
inline constexpr int max_shadow_layers = MAX_SHADOW_LAYERS;
inline constexpr int max_emitter_triangles = MAX_EMITTER_TRIANGLES;

static_assert(sizeof(LightUniforms) == 64 + 7 * 16);
static_assert(sizeof(FrameUniforms) == 64 + max_shadow_layers * (64 + 16) + 5 * 16 + sizeof(LightUniforms) * max_lights +
                                            3 * max_emitter_triangles * 16);

// Everything a frame needs to know, in shader units, but the probes' own
// block (frame/probe_uniforms.hpp). `ambient` and `radius` are the resolved
// values (defaults already applied). The frame renders the scene's first
// light_views.size() lights (at most max_lights), each with its shadow maps' views.
FrameUniforms make_frame_uniforms(const scene::Scene& scene, std::span<const LightView> light_views,
                                  const RenderSettings& settings, glm::vec3 ambient, float radius);

}  // namespace xilight::render
