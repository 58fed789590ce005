#include "gi/octahedral.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace xilight::gi {

// octahedral_encode, octahedral_decode and their sign_not_zero: the shaders' own lines.
using namespace glm;
#include "octahedral.glsl"

glm::vec3 texel_direction(std::uint32_t x, std::uint32_t y, std::uint32_t n) {
    const glm::vec2 uv((static_cast<float>(x) + 0.5f) / static_cast<float>(n),
                       (static_cast<float>(y) + 0.5f) / static_cast<float>(n));
    return octahedral_decode(uv * 2.0f - 1.0f);
}

glm::uvec2 border_source(std::uint32_t x, std::uint32_t y, std::uint32_t n) {
    const std::uint32_t last = n + 1;
    if (x == 0 && y == 0) return {n, n};
    if (x == last && y == 0) return {1, n};
    if (x == 0 && y == last) return {n, 1};
    if (x == last && y == last) return {1, 1};
    if (y == 0) return {last - x, 1};
    if (y == last) return {last - x, n};
    if (x == 0) return {1, last - y};
    if (x == last) return {n, last - y};
    throw std::invalid_argument("border_source: (" + std::to_string(x) + ", " + std::to_string(y) +
                                ") is not a border texel");
}

std::vector<glm::vec3> sphere_directions(std::uint32_t count) {
    if (count == 0) throw std::invalid_argument("sphere_directions: count must be at least 1");
    const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
    std::vector<glm::vec3> result;
    result.reserve(count);
    for (std::uint32_t i = 0; i < count; ++i) {
        const double z = 1.0 - (2.0 * i + 1.0) / count;
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        const double phi = golden_angle * i;
        result.emplace_back(static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)),
                            static_cast<float>(z));
    }
    return result;
}

}  // namespace xilight::gi
