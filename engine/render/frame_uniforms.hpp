// The C++ twin of shaders/frame.glsl (std140: every member a vec4 or mat4).
#pragma once

#include "render/light_view.hpp"
#include "render/settings.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <optional>

namespace xilight::render {

inline constexpr int max_emitter_triangles = 16;

struct FrameUniforms {
    glm::mat4 camera_view_proj;
    glm::mat4 light_views[6];  // one per shadow-map layer
    glm::mat4 light_proj;
    glm::vec4 camera_position;
    glm::vec4 light_position;   // w: light type, see frame.glsl
    glm::vec4 light_direction;
    glm::vec4 light_color;
    glm::vec4 spot_cones;
    glm::vec4 ambient;
    glm::vec4 shadow;           // near, far, orthographic, texel size
    glm::vec4 seed;             // radius, samples, texels per side of a shadow-map layer
    glm::ivec4 counts;          // emitter triangles, shadow-map layers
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
static_assert(sizeof(FrameUniforms) == 8 * 64 + 8 * 16 + 16 + 3 * max_emitter_triangles * 16 + 7 * 16);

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
FrameUniforms make_frame_uniforms(const scene::Scene& scene, const LightView& light_view, const RenderSettings& settings,
                                  glm::vec3 ambient, float radius, const ProbeVolume* probes);

}  // namespace xilight::render
