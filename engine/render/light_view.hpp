// The shadow-casting light's view and projection, fitted to the scene.
#pragma once

#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <cstdint>

namespace xilight::render {

struct LightView {
    glm::mat4 view{1.0f};  // world -> light view space (looks down -z)
    glm::mat4 proj{1.0f};  // light view -> Vulkan clip space (y down, reversed depth: 1 at near, 0 at far)
    float near = 0.0f;     // depth range along the light's axis
    float far = 1.0f;
    bool orthographic = false;
    // World size of one shadow-map texel: at unit depth (perspective) or anywhere (orthographic).
    float texel_size = 0.0f;
};

// Perspective from the light's position along its axis (the emitter's normal
// for area lights, towards the scene for point lights), orthographic for
// directional lights. The frustum covers every vertex deeper than a quarter of
// the scene's depth below the light, up to 80 degrees off the axis; receivers
// outside it count as lit. near is half the depth of the nearest vertex in
// front of the light, so geometry coplanar with an emitter (the Cornell box's
// ceiling) does not squeeze the depth range.
LightView fit_light_view(const scene::Scene& scene, const scene::Light& light, std::uint32_t map_size);

}  // namespace xilight::render
