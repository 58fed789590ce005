// How each probe's irradiance tile is made from its rays (gi_blend.comp):
// interior texel n gets E(n) = pi * sum(L_k cos_k) / sum(cos_k) over the
// rays k of n's hemisphere, cos_k = dot(n, d_k) > 0, which is exact for
// uniform radiance. The ray directions are the same for every probe and
// every update, so the weights are fixed: each texel keeps the list of the
// rays it sums, with their weights pi cos_k / sum(cos), and an update only
// multiplies and adds (half the rays of a probe, not all of them).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace xilight::gi {

struct BlendTerm {
    std::uint32_t ray = 0;
    float weight = 0.0f;
};

// Ends a texel's list where it holds fewer terms than there are rays.
inline constexpr std::uint32_t end_of_terms = 0xffffffffu;

// Texel t = y * interior + x of an interior x interior tile has its terms at
// [t * rays, (t + 1) * rays), in ray order, ended by end_of_terms.
std::vector<BlendTerm> blend_terms(const std::vector<glm::vec3>& directions, std::uint32_t interior);

}  // namespace xilight::gi
