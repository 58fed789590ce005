// The BVH finds exactly what testing every triangle finds, for rays and segments.
#include "gi/bvh.hpp"

#include "gi/octahedral.hpp"
#include "random_triangles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
    std::uniform_real_distribution<float> small(-1.0f, 1.0f);
    const std::vector<Triangle> triangles = random_triangles(random, 400, -10.0f, 10.0f, 1.0f);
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

TEST(Bvh, ASegmentIsBlockedExactlyWhenTheClosestHitLiesWithinIt) {
    std::mt19937 random(11);
    std::uniform_real_distribution<float> coord(-10.0f, 10.0f), length(0.1f, 25.0f);
    const std::vector<Triangle> triangles = random_triangles(random, 400, -10.0f, 10.0f, 1.0f);
    const Bvh bvh(triangles);
    int blocked = 0, clear = 0;
    for (const glm::vec3& d : sphere_directions(500)) {
        const glm::vec3 from(coord(random), coord(random), coord(random));
        const glm::vec3 to = from + d * length(random);
        const Hit h = bvh.closest(from, d);
        // Far from the ends (where the two parametrisations round differently).
        const float reach = glm::length(to - from);
        if (h.hit() && std::abs(h.distance - reach) < 1e-3f * reach) continue;
        const bool expected = h.hit() && h.distance < reach;
        EXPECT_EQ(bvh.blocked(from, to), expected);
        (expected ? blocked : clear) += 1;
    }
    EXPECT_GT(blocked, 30);
    EXPECT_GT(clear, 30);
}

TEST(Bvh, TheEndsOfASegmentDoNotBlockIt) {
    const std::vector<Triangle> tri = {{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, 0}};
    const Bvh bvh(tri);
    EXPECT_TRUE(bvh.blocked({0, 0, 1}, {0, 0, -1}));
    EXPECT_TRUE(bvh.blocked({0, 0, -1}, {0, 0, 1}));  // either side
    EXPECT_FALSE(bvh.blocked({0, 0, 1}, {0, 0, 0.5f}));
    EXPECT_FALSE(bvh.blocked({0, 0, 1}, {0, 0, 0}));  // ending on the triangle
    EXPECT_FALSE(bvh.blocked({2, 0, 1}, {2, 0, -1}));  // beside it
    EXPECT_FALSE(Bvh(std::vector<Triangle>{}).blocked({0, 0, 1}, {0, 0, -1}));
}

// Walks the packed tree as shaders/bvh.glsl does, without a stack: the
// triangles whose leaves a segment's boxes lead to.
std::vector<std::uint32_t> leaves_reached(const PackedBvh& packed, glm::vec3 lo, glm::vec3 hi) {
    std::vector<std::uint32_t> found;
    std::uint32_t node = 0;
    const auto end = static_cast<std::uint32_t>(packed.nodes.size());
    while (node < end) {
        const PackedBvhNode& n = packed.nodes[node];
        if (glm::any(glm::lessThan(n.hi, lo)) || glm::any(glm::greaterThan(n.lo, hi))) {
            node = n.miss;
            continue;
        }
        if (n.count == 0) {
            ++node;
            continue;
        }
        for (std::uint32_t i = n.first; i < n.first + n.count; ++i) found.push_back(i);
        node = n.miss;
    }
    return found;
}

TEST(Bvh, ThePackedTreeVisitsEveryTriangleOnceWithoutAStack) {
    std::mt19937 random(5);
    const std::vector<Triangle> triangles = random_triangles(random, 300, -10.0f, 10.0f, 0.5f);
    const PackedBvh packed = Bvh(triangles).packed();
    ASSERT_EQ(packed.triangles.size(), 3 * triangles.size());
    // A box around everything reaches every leaf once, so every triangle once.
    std::vector<std::uint32_t> all = leaves_reached(packed, glm::vec3(-20.0f), glm::vec3(20.0f));
    std::sort(all.begin(), all.end());
    ASSERT_EQ(all.size(), triangles.size());
    for (std::uint32_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i], i);
    // A small box reaches at least the triangles that overlap it, and few others.
    const glm::vec3 lo(-2.0f), hi(2.0f);
    const std::vector<std::uint32_t> some = leaves_reached(packed, lo, hi);
    for (std::uint32_t t = 0; t < triangles.size(); ++t) {
        const glm::vec3 a(packed.triangles[3 * t]), b = a + glm::vec3(packed.triangles[3 * t + 1]),
                        c = a + glm::vec3(packed.triangles[3 * t + 2]);
        const glm::vec3 t_lo = glm::min(a, glm::min(b, c)), t_hi = glm::max(a, glm::max(b, c));
        if (glm::any(glm::lessThan(t_hi, lo)) || glm::any(glm::greaterThan(t_lo, hi))) continue;
        EXPECT_NE(std::find(some.begin(), some.end(), t), some.end()) << "triangle " << t;
    }
    EXPECT_LT(some.size(), triangles.size() / 4);
    // An empty tree is one node that leads straight to the end.
    const PackedBvh empty = Bvh(std::vector<Triangle>{}).packed();
    ASSERT_EQ(empty.nodes.size(), 1u);
    EXPECT_TRUE(leaves_reached(empty, glm::vec3(-1.0f), glm::vec3(1.0f)).empty());
}

}  // namespace
}  // namespace xilight::gi
