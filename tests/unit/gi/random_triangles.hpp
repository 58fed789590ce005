// Triangles scattered at random for the BVH tests: `count` of them, each
// with its corners within `size` of a centre drawn in [lo, hi) on each axis,
// ids in order.
#pragma once

#include "gi/bvh.hpp"

#include <random>
#include <vector>

namespace xilight::gi {

inline std::vector<Triangle> random_triangles(std::mt19937& random, std::uint32_t count, float lo, float hi, float size) {
    std::uniform_real_distribution<float> coord(lo, hi), small(-size, size);
    auto near = [&](glm::vec3 c) { return c + glm::vec3(small(random), small(random), small(random)); };
    std::vector<Triangle> triangles;
    for (std::uint32_t i = 0; i < count; ++i) {
        const glm::vec3 c(coord(random), coord(random), coord(random));
        const glm::vec3 a = near(c), b = near(c);
        triangles.push_back({a, b, near(c), i});
    }
    return triangles;
}

}  // namespace xilight::gi
