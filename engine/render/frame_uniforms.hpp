// The C++ twin of shaders/frame.glsl (std140: every member a vec4 or mat4).
#pragma once

#include "render/light_view.hpp"
#include "render/settings.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <optional>
#include <span>

namespace xilight::render {

// The frame's capacity for lights (shaders/frame.glsl): a scene's lights
// beyond max_lights are left out with a note, and its area lights together
// may have at most max_emitter_triangles triangles.
inline constexpr int max_lights = 8;
inline constexpr int max_shadow_layers = 96;
inline constexpr int max_emitter_triangles = 64;

struct LightUniforms {
    glm::mat4 proj;
    glm::vec4 position;   // w: light type, see frame.glsl
    glm::vec4 direction;
    glm::vec4 color;
    glm::vec4 cones;      // cos(outer), cos(inner), radius
    glm::vec4 shadow;     // near, far, orthographic, texel size
    glm::ivec4 layers;    // first shadow-map layer, layers per eye, texels per side, eyes
    glm::ivec4 emitter;   // first triangle, triangles
};
static_assert(sizeof(LightUniforms) == 64 + 7 * 16);

struct FrameUniforms {
    glm::mat4 camera_view_proj;
    glm::mat4 light_views[max_shadow_layers];
    glm::vec4 layer_eye[max_shadow_layers];  // xyz: where each layer looks from, w: its light
    glm::vec4 camera_position;
    glm::vec4 camera_forward;   // view direction; w: 1 orthographic
    glm::vec4 ambient;
    glm::vec4 seed;             // radius, samples, pcf kernel
    glm::ivec4 counts;          // lights
    LightUniforms lights[max_lights];
    glm::vec4 emitter[3 * max_emitter_triangles];
    // Indirect light from probes (zero without them; frame.glsl says what each holds).
    glm::vec4 sky;
    glm::vec4 probe_origin;
    glm::vec4 probe_spacing;
    glm::uvec4 probe_counts;
    glm::uvec4 probe_atlas;
    glm::vec4 probe_atlas_size;
    glm::vec4 gi;
};
static_assert(sizeof(FrameUniforms) == 64 + max_shadow_layers * (64 + 16) + 5 * 16 + sizeof(LightUniforms) * max_lights +
                                            3 * max_emitter_triangles * 16 + 7 * 16);

class ProbeVolume;

// The camera the frame is seen through: the scene's, or one at `pose`. A
// pose keeps the scene camera's near plane and moves the far plane out as far
// as the whole scene is from it, so that no zoom or flight clips the scene.
scene::Camera camera_for(const scene::Scene& scene, const std::optional<CameraPose>& pose);
// A pose that sees what `camera` sees (target one unit ahead).
CameraPose pose_of(const scene::Camera& camera);

// Everything a frame needs to know, in shader units. `ambient` and `radius`
// are the resolved values (defaults already applied).
// `probes` is null without probe-computed indirect light.
// The frame renders the scene's first light_views.size() lights (at most
// max_lights), each with its shadow maps' views.
FrameUniforms make_frame_uniforms(const scene::Scene& scene, std::span<const LightView> light_views,
                                  const RenderSettings& settings,
                                  glm::vec3 ambient, float radius, const ProbeVolume* probes);

}  // namespace xilight::render
