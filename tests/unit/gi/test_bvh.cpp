// The BVH finds exactly what testing every triangle finds.
#include "gi/bvh.hpp"

#include "gi/octahedral.hpp"

#include <gtest/gtest.h>

#include <random>

namespace xilight::gi {
namespace {

Hit brute_force(const std::vector<Triangle>& triangles, glm::vec3 o, glm::vec3 d) {
    Hit best;
    for (const Triangle& t : triangles) {
        const Bvh one(std::vector<Triangle>{t});
        const Hit h = one.closest(o, d);
        if (h.distance < best.distance || (h.hit() && h.distance == best.distance && h.id < best.id)) best = h;
    }
    return best;
}

TEST(Bvh, AgreesWithTestingEveryTriangle) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> coord(-10.0f, 10.0f), small(-1.0f, 1.0f);
    std::vector<Triangle> triangles;
    for (std::uint32_t i = 0; i < 400; ++i) {
        const glm::vec3 c(coord(random), coord(random), coord(random));
        triangles.push_back({c + glm::vec3(small(random), small(random), small(random)),
                             c + glm::vec3(small(random), small(random), small(random)),
                             c + glm::vec3(small(random), small(random), small(random)), i});
    }
    const Bvh bvh(triangles);
    EXPECT_GT(bvh.node_count(), 50u);
    int hits = 0;
    for (const glm::vec3& d : sphere_directions(300)) {
        const glm::vec3 o(small(random), small(random), small(random));
        const Hit a = bvh.closest(o, d), b = brute_force(triangles, o, d);
        ASSERT_EQ(a.hit(), b.hit());
        if (!a.hit()) continue;
        ++hits;
        EXPECT_EQ(a.id, b.id);
        EXPECT_EQ(a.distance, b.distance);
        EXPECT_EQ(a.front, b.front);
    }
    EXPECT_GT(hits, 30);
}

TEST(Bvh, FrontMeansTheCounterClockwiseSideAndLimitsAreRespected) {
    // Counter-clockwise seen from +z: the front faces +z.
    const std::vector<Triangle> tri = {{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, 3}};
    const Bvh bvh(tri);
    const Hit from_above = bvh.closest({0, 0, 2}, {0, 0, -1});
    ASSERT_TRUE(from_above.hit());
    EXPECT_TRUE(from_above.front);
    EXPECT_EQ(from_above.id, 3u);
    EXPECT_FLOAT_EQ(from_above.distance, 2.0f);
    EXPECT_FALSE(bvh.closest({0, 0, -2}, {0, 0, 1}).front);
    EXPECT_FALSE(bvh.closest({0, 0, 2}, {0, 0, -1}, 0.0f, 1.5f).hit());
    EXPECT_FALSE(bvh.closest({0, 0, 2}, {0, 0, 1}).hit());
    EXPECT_FALSE(Bvh(std::vector<Triangle>{}).closest({0, 0, 0}, {1, 0, 0}).hit());
}

}  // namespace
}  // namespace xilight::gi
