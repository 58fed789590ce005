// Every rendered light's shadow-map layout for a frame: what the Renderer
// fits at start-up, GPU-free (tests/hard reads it to know the maps' texels).
#pragma once

#include "render/light_view.hpp"
#include "render/settings.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace xilight::render {

// The shadow maps' views of each light the frame renders: the scene's first
// max_lights. A light gets none under phong, or where it shadows nothing
// (lighting/shadow_casting.hpp). A directional light's map is cut into
// cascades where the camera sees a small part of the scene (cascades.hpp).
// With soft, an area light's maps (or a point or spot light's with a
// radius) look from points over its emitter, as many as the frame's layers
// leave room for (a note says when that is fewer than asked), each map
// smaller so that the light's maps hold about as many texels as one.
// `settings` are checked ones: the shadow map within the device's limit.
std::vector<LightView> fit_light_views(const scene::Scene& scene, const RenderSettings& settings,
                                       std::vector<std::string>& notes);

}  // namespace xilight::render
