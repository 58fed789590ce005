// Where render space's origin lies, and how finely a file holds its positions.
//
// The renderer works in single precision (vertex positions, matrices, shadow
// depths, probe lookups). A float32 holds about 7 digits, so a scene whose
// coordinates are large against its size loses its shape and its shadows.
// The loader composes node transforms in double precision and moves the
// scene to render space (Scene::origin), where it sits near zero; what it
// cannot undo is precision a file's float32 vertices lost already.
#pragma once

#include <glm/glm.hpp>

namespace xilight::scene {

// The origin for a scene whose world-space bounds are [min, max]. A scene
// whose centre is within near_origin_diagonals of its diagonal from its
// file's origin keeps origin 0: float32 holds it within 5 bits of what it
// holds at zero, and its positions are the file's world positions. A farther one
// gets, per axis, the multiple of q nearest the centre, where q is the
// smallest power of two at least the diagonal, and so lands within q/2 of
// zero. A power-of-two grid keeps the origin's digits few, so that world =
// render + origin is exact in double precision for points within 2^29 times
// their own size of the origin, and a printed world point reads back as the
// render-space float it came from.
inline constexpr double near_origin_diagonals = 16.0;
glm::dvec3 render_origin(const glm::dvec3& min, const glm::dvec3& max);

// The spacing of float32 values at `magnitude` (the unit in the last place);
// of double values with double_step.
double float_step(double magnitude);
double double_step(double magnitude);

// The loader warns when the file holds its world positions less finely than
// this fraction of the scene's diagonal: a pixel of a 1000-pixel image that
// frames the scene.
inline constexpr double position_precision_limit = 1e-3;

}  // namespace xilight::scene
