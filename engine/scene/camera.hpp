// View and projection matrices of a scene Camera, for Vulkan.
//
// Conventions:
// - World and view space are right-handed; view space looks down -Z with +Y up,
//   so +X is to the right of the image.
// - Clip space is Vulkan's: x to the right, y DOWN (NDC y = -1 is the top row
//   of the framebuffer, with the usual positive-height viewport), depth 0 at
//   znear and 1 at zfar.
// - Pixel coordinates are continuous: x to the right, y down, (0, 0) the
//   top-left corner of the image and (width, height) its bottom-right corner;
//   pixel (i, j) covers [i, i+1) x [j, j+1), its centre is (i + 0.5, j + 0.5).
#pragma once

#include "scene/scene.hpp"

#include <glm/glm.hpp>

namespace xilight::scene {

// World to view space (a right-handed look-at along camera.forward).
glm::mat4 view_matrix(const Camera& camera);

// View space to Vulkan clip space; `aspect` is width / height, yfov (or an
// orthographic camera's ymag) is vertical.
glm::mat4 projection_matrix(const Camera& camera, float aspect);

// Where a world-space point lands on an image of `image_size` pixels seen
// through `camera` (aspect = width / height). The point must be in front of
// a perspective camera.
glm::vec2 project_to_pixel(const Camera& camera, glm::uvec2 image_size, glm::vec3 world);

}  // namespace xilight::scene
