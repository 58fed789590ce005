// The probes' update status as gi_check.comp and gi_blend.comp keep it, for C++.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace xilight::render {

// shaders/gi_status_block.glsl compiled as C++ with GLM's types.
namespace shader_blocks {
using namespace glm;  // uint, uvec4
#define GI_STATUS_BEGIN struct GiStatus {
#define GI_STATUS_END };
#include "gi_status_block.glsl"
#undef GI_STATUS_BEGIN
#undef GI_STATUS_END
}  // namespace shader_blocks

using GiStatus = shader_blocks::GiStatus;
static_assert(sizeof(GiStatus) == 64);
inline constexpr std::uint32_t relight_groups_offset = 32;
inline constexpr std::uint32_t blend_groups_offset = 48;

}  // namespace xilight::render
