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
    // Point lights only: vertices behind the light or beyond its frustum,
    // which its light reaches without any shadow test.
    std::size_t unshadowed_vertices = 0;
};

// Perspective from the light's position along its axis (the emitter's normal
// for area lights, towards the scene for point lights), orthographic for
// directional lights. The frustum covers every vertex in front of the light,
// up to 80 degrees off the axis (less for a spot light's cone); receivers
// outside it count as lit. near is half the nearest depth of any triangle
// clipped to the frustum, leaving out surfaces coplanar with the light (the
// Cornell box's ceiling around its emitter), which would squeeze the depth
// range to nothing (docs/robustness.md).
LightView fit_light_view(const scene::Scene& scene, const scene::Light& light, std::uint32_t map_size);

}  // namespace xilight::render
