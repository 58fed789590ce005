// A flat-shaded quad for the render unit tests' scenes.
#pragma once

#include "scene/scene.hpp"

namespace xilight::render::test_scenes {

// Corners a, b, c, d counter-clockwise seen from its front, two triangles.
inline scene::Primitive flat_quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    scene::Primitive p;
    for (const glm::vec3& corner : {a, b, c, d}) p.vertices.push_back({.position = corner, .normal = n});
    p.indices = {0, 1, 2, 0, 2, 3};
    return p;
}

}  // namespace xilight::render::test_scenes
