#include "gi/probe_blend.hpp"

#include "gi/octahedral.hpp"

#include <numbers>

namespace xilight::gi {

std::vector<BlendTerm> blend_terms(const std::vector<glm::vec3>& directions, std::uint32_t interior) {
    const std::size_t rays = directions.size();
    std::vector<BlendTerm> terms(std::size_t{interior} * interior * rays, BlendTerm{end_of_terms, 0.0f});
    for (std::uint32_t y = 0; y < interior; ++y) {
        for (std::uint32_t x = 0; x < interior; ++x) {
            const glm::vec3 n = texel_direction(x, y, interior);
            BlendTerm* list = &terms[(std::size_t{y} * interior + x) * rays];
            float total = 0.0f;
            std::size_t count = 0;
            for (std::size_t k = 0; k < rays; ++k) {
                const float c = glm::dot(n, directions[k]);
                if (c <= 0.0f) continue;
                list[count++] = {static_cast<std::uint32_t>(k), c};
                total += c;
            }
            for (std::size_t j = 0; j < count; ++j) list[j].weight *= std::numbers::pi_v<float> / total;
        }
    }
    return terms;
}

}  // namespace xilight::gi
