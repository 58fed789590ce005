// Sample directions on the hemisphere around a surface normal (thesis eq. 3.15
// takes N points on a hemisphere of radius r centred at the shaded point).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace xilight::lighting {

// Upper bound on a hemisphere sample set (the thesis's largest is 2592).
constexpr std::uint32_t max_hemisphere_samples = 4096;

// `count` unit directions on the hemisphere z > 0 (z = the surface normal in
// tangent space), deterministic and evenly spread over the hemisphere's area:
// a spherical Fibonacci (golden-angle) spiral with
//   z_i = 1 - (i + 0.5) / count,  phi_i = i * golden_angle,  golden_angle = π (3 - √5),
//   direction_i = (sqrt(1 - z_i²) cos phi_i, sqrt(1 - z_i²) sin phi_i, z_i).
// z is uniform in (0, 1), i.e. uniform in area (Archimedes), and no point lies
// on the horizon. Throws std::invalid_argument for count 0 or above
// max_hemisphere_samples.
std::vector<glm::vec3> hemisphere_points(std::uint32_t count);

// A right-handed orthonormal basis (columns: tangent, bitangent, n) for a unit
// normal n, so tangent_frame(n) * d maps a tangent-space direction d to world
// space. Duff et al. 2017, "Building an Orthonormal Basis, Revisited":
// branch-free except for the sign of n.z, exact at n = ±z.
glm::mat3 tangent_frame(glm::vec3 n);

}  // namespace xilight::lighting
