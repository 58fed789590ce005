// The octahedral map (Cigolle et al. 2014): a unit sphere folded onto the
// square [-1, 1]^2, as the probes' irradiance tiles store it. The fold itself
// is shaders/octahedral.glsl, which octahedral.cpp compiles as C++.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace xilight::gi {

// Square coordinates in [-1, 1]^2 of a unit direction.
glm::vec2 octahedral_encode(glm::vec3 direction);
// The unit direction of square coordinates in [-1, 1]^2.
glm::vec3 octahedral_decode(glm::vec2 square);

// The direction at the centre of texel (x, y) of an n x n tile's interior.
glm::vec3 texel_direction(std::uint32_t x, std::uint32_t y, std::uint32_t n);

// A tile is n x n interior texels framed by a one-texel border, which repeats
// the interior texel across the fold so that bilinear filtering is seamless.
// For border texel (x, y) of an (n + 2)-wide tile, the interior texel it copies.
glm::uvec2 border_source(std::uint32_t x, std::uint32_t y, std::uint32_t n);

// `count` unit directions spread evenly over the whole sphere: a spherical
// Fibonacci spiral, z_i = 1 - (2i + 1) / count, phi_i = i * golden angle.
// Deterministic, so every update of every probe traces the same rays.
std::vector<glm::vec3> sphere_directions(std::uint32_t count);

}  // namespace xilight::gi
