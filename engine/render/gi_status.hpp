// The probes' update status as gi_check.comp and gi_blend.comp keep it: the
// C++ twin of shaders/gi_status.glsl (std430).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace xilight::render {

struct GiStatus {
    std::uint32_t max_change;    // float bits
    std::uint32_t max_value;     // float bits
    std::uint32_t previous_max;  // float bits
    std::uint32_t updates;
    std::uint32_t converged;
    std::uint32_t last_change;    // float bits
    std::uint32_t ratio;          // float bits
    std::uint32_t extrapolation;  // float bits
    glm::uvec4 relight_groups;   // indirect dispatch arguments of the next update
    glm::uvec4 blend_groups;
};
static_assert(sizeof(GiStatus) == 64);
inline constexpr std::uint32_t relight_groups_offset = 32;
inline constexpr std::uint32_t blend_groups_offset = 48;

}  // namespace xilight::render
