// Points spread over an area light's emitter: the soft technique renders a
// shadow map from each and weights their verdicts (docs/method.md).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace xilight::lighting {

// Upper bound on the points per area light (the frame's shadow-map layers bound it further).
constexpr std::uint32_t max_light_samples = 64;

// `count` points on the emitter whose triangles are `corners` (three per
// triangle), each standing for an equal share of its area, stratified ("N
// rooks"): cut into `count` strips of equal area across its first axis (its
// longest outline edge), each strip holds one point, and each in a
// different one of `count` equal parts along the strip. On a rectangle that
// is one point in each of `count` equal strips along either side, so that an
// occluder's edge running along a side passes over them one at a time. From 5 points on, four
// of them lie near the corners. Deterministic; the areas are counted over a
// dense Hammersley set of the emitter. Throws std::invalid_argument for
// count 0, count above max_light_samples, or an emitter of no area.
std::vector<glm::vec3> area_light_samples(std::span<const glm::vec3> corners, std::uint32_t count);

// A disc of `radius` around `centre` across `axis` (unit), as a fan of
// `sides` triangles: the outline of a ball light seen along its axis, which
// area_light_samples spreads points over.
std::vector<glm::vec3> disc_triangles(glm::vec3 centre, glm::vec3 axis, float radius, int sides = 32);

}  // namespace xilight::lighting
