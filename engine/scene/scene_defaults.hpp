// What the loader uses when a file has no camera or no light, and the far
// plane of a camera that has none.
#pragma once

#include "scene/scene.hpp"

namespace xilight::scene {

// Looks along -Z at the bounds' centre from the +Z side with a 45 degree
// vertical field of view, far enough back for the bounding sphere to fit the
// view (vertically, and horizontally for aspect ratios of 1 or more).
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
