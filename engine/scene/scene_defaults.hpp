// What the loader uses when a file has no camera or no light, the far plane
// of a camera that has none, and framing: a camera placed so that the
// scene's bounds fill the view.
#pragma once

#include "scene/scene.hpp"

namespace xilight::scene {

// Where the default camera looks from: above and to the side of the scene
// (30 degrees up, 45 degrees around from +Z towards +X), the three-quarter
// view glTF viewers start with. Unit length, from the scene towards the camera.
glm::vec3 default_view_side();

// A camera looking along `forward` (unit) with `up` (not parallel to it)
// and a vertical field of view `yfov` (radians), at the distance where the
// bounding sphere of `bounds` fits the view of an image `aspect` = width /
// height, aimed at the bounds' centre. Its planes bracket the sphere.
Camera framing_camera(const Bounds& bounds, glm::vec3 forward, glm::vec3 up, float yfov, float aspect);

// The three-quarter view of default_view_side() with a 45 degree vertical
// field of view, framing the bounds for aspect ratios of 1 or more.
// is_default is set.
Camera default_camera(const Bounds& bounds);

// A white point light at (center.x, max.y - 0.05 * extent.y, center.z), just
// under the top of the scene. Its intensity, in W/sr, is the bounding radius
// squared, so the irradiance one bounding radius away is 1 W/m^2 whatever the
// scene's scale (unlike a distance to the centre, which is zero for a flat
// scene). is_default is set.
Light default_light(const Bounds& bounds);

// 1.1 times the distance from `position` to the farthest corner of `bounds`,
// and at least twice `znear`: every point of the scene lies before it.
float far_plane_for_bounds(const glm::vec3& position, float znear, const Bounds& bounds);

}  // namespace xilight::scene
