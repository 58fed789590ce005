// Irradiance from uniform Lambertian area lights, in closed form.
#pragma once

#include <glm/glm.hpp>

#include <span>

namespace xilight::lighting {

// The cosine-weighted solid angle  ∫ max(0, n·ω) dω  that the polygon subtends
// at p, over the part of it above the tangent plane through p with unit normal n
// (the 1/π of the form factor is NOT included). Irradiance at p from a uniform
// Lambertian emitter of radiance L is therefore E = L * polygon_form_factor(...),
// and the result lies in [0, π].
//
// The polygon is planar and one-sided: its vertices run counter-clockwise seen
// from the emitting side (the right-hand-rule normal points that way). A point
// behind the emitter's plane or on it receives 0, as does a degenerate polygon.
// Never returns NaN.
float polygon_form_factor(std::span<const glm::vec3> polygon, glm::vec3 p, glm::vec3 n);

// Sum of polygon_form_factor over consecutive vertex triples (a triangle list
// such as scene::Light::triangles). Throws std::invalid_argument when the
// vertex count is not a multiple of 3.
float triangle_list_form_factor(std::span<const glm::vec3> triangles, glm::vec3 p, glm::vec3 n);

// The area of one triangle, and of a triangle list (three corners each, as
// scene::Light::triangles), in double.
double triangle_area(glm::vec3 a, glm::vec3 b, glm::vec3 c);
double triangle_list_area(std::span<const glm::vec3> triangles);

}  // namespace xilight::lighting
