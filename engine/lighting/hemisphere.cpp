#include "lighting/hemisphere.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace xilight::lighting {

std::vector<glm::vec3> hemisphere_points(std::uint32_t count)
{
    if (count == 0 || count > max_hemisphere_samples)
        throw std::invalid_argument("hemisphere_points: count must be in [1, " +
                                    std::to_string(max_hemisphere_samples) + "], got " +
                                    std::to_string(count));
    // Double precision: phi reaches ~1e4 radians, where a float's cosine
    // would already be off by ~1e-3.
    const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
    std::vector<glm::vec3> points;
    points.reserve(count);
    for (std::uint32_t i = 0; i < count; ++i) {
        const double z = 1.0 - (i + 0.5) / count;
        const double radius = std::sqrt(1.0 - z * z);
        const double phi = i * golden_angle;
        points.emplace_back(static_cast<float>(radius * std::cos(phi)),
                            static_cast<float>(radius * std::sin(phi)), static_cast<float>(z));
    }
    return points;
}

glm::mat3 tangent_frame(glm::vec3 n)
{
    // The formula is singular at n.z = -sign, so the sign of n.z picks the
    // variant that is far from its singularity.
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float b = n.x * n.y * a;
    const glm::vec3 tangent(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
    const glm::vec3 bitangent(b, sign + n.y * n.y * a, -n.y);
    return glm::mat3(tangent, bitangent, n);
}

}  // namespace xilight::lighting
