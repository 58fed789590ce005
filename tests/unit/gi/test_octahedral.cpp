// The octahedral map, its tile borders, the probes' ray directions and the
// atlas their tiles lie in (shaders/octahedral.glsl and probe_atlas.glsl as C++).
#include "gi/octahedral.hpp"
#include "gi/probe_atlas.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

namespace xilight::gi {
namespace {

TEST(Octahedral, EncodeThenDecodeGivesTheDirectionBack) {
    for (const glm::vec3& d : sphere_directions(500)) {
        const glm::vec2 s = octahedral_encode(d);
        EXPECT_LE(std::abs(s.x), 1.0f);
        EXPECT_LE(std::abs(s.y), 1.0f);
        EXPECT_LT(glm::distance(octahedral_decode(s), d), 1e-5f);
    }
}

TEST(Octahedral, AxisAlignedDirectionsSurviveTheFold) {
    // A sign function that returns 0 on an axis would send -z to the centre.
    const glm::vec3 axes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::vec3& d : axes) EXPECT_LT(glm::distance(octahedral_decode(octahedral_encode(d)), d), 1e-6f);
    EXPECT_EQ(glm::length(octahedral_encode({0, 0, -1})), std::sqrt(2.0f));  // a corner, not the centre
}

// The direction at the centre of a texel of the tile extended beyond its
// interior: the square continues across each edge by the octahedron's fold.
glm::vec3 extended_texel_direction(int x, int y, int n) {
    glm::vec2 s((static_cast<float>(x) - 0.5f) / n * 2.0f - 1.0f, (static_cast<float>(y) - 0.5f) / n * 2.0f - 1.0f);
    // Reflect through the edge point: (s beyond an edge) is (-s.x, 2 sign - s.y) etc.
    if (s.x < -1.0f) s = {-2.0f - s.x, -s.y};
    if (s.x > 1.0f) s = {2.0f - s.x, -s.y};
    if (s.y < -1.0f) s = {-s.x, -2.0f - s.y};
    if (s.y > 1.0f) s = {-s.x, 2.0f - s.y};
    return octahedral_decode(s);
}

TEST(Octahedral, BorderTexelsCopyTheTexelAcrossTheFold) {
    for (std::uint32_t n : {6u, 8u, 16u}) {
        for (std::uint32_t y = 0; y < n + 2; ++y) {
            for (std::uint32_t x = 0; x < n + 2; ++x) {
                if (x > 0 && y > 0 && x <= n && y <= n) continue;
                const glm::uvec2 source = border_source(x, y, n);
                ASSERT_GE(source.x, 1u);
                ASSERT_LE(source.x, n);
                ASSERT_GE(source.y, 1u);
                ASSERT_LE(source.y, n);
                const glm::vec3 here = extended_texel_direction(static_cast<int>(x), static_cast<int>(y), static_cast<int>(n));
                const glm::vec3 there = texel_direction(source.x - 1, source.y - 1, n);
                EXPECT_LT(glm::distance(here, there), 1e-5f) << "tile " << n << ", border texel " << x << "," << y;
            }
        }
    }
    EXPECT_THROW(border_source(3, 3, 8), std::invalid_argument);
}

TEST(SphereDirections, UnitLengthAndEvenlySpread) {
    const auto d = sphere_directions(256);
    ASSERT_EQ(d.size(), 256u);
    glm::dvec3 sum(0.0);
    for (const glm::vec3& v : d) {
        EXPECT_NEAR(glm::length(v), 1.0f, 1e-6f);
        sum += glm::dvec3(v);
    }
    EXPECT_LT(glm::length(sum) / 256.0, 0.01);  // no direction favoured
    // Every direction of the sphere has a ray within about a ray's spacing.
    for (const glm::vec3& probe : sphere_directions(1000)) {
        float best = -1.0f;
        for (const glm::vec3& v : d) best = std::max(best, glm::dot(probe, v));
        EXPECT_GT(best, std::cos(0.2f));
    }
    EXPECT_THROW(sphere_directions(0), std::invalid_argument);
}

// Every probe's tile, border included, lies inside the atlas, and no two
// tiles share a texel: the origins are distinct multiples of the tile size.
TEST(ProbeAtlas, EveryTileLiesInsideTheAtlasAndNoTwoOverlap) {
    for (const std::uint32_t probes : {1u, 2u, 7u, 512u, 1000u}) {
        const AtlasLayout atlas = AtlasLayout::for_probes(probes, 6);
        EXPECT_GE(atlas.columns * atlas.rows, probes);
        std::set<std::pair<std::uint32_t, std::uint32_t>> origins;
        for (std::uint32_t p = 0; p < probes; ++p) {
            const glm::uvec2 first = atlas.texel(p, 0, 0), last = atlas.texel(p, atlas.tile() - 1, atlas.tile() - 1);
            EXPECT_EQ(first.x % atlas.tile(), 0u);
            EXPECT_EQ(first.y % atlas.tile(), 0u);
            EXPECT_LT(last.x, atlas.width()) << probes << " probes, probe " << p;
            EXPECT_LT(last.y, atlas.height()) << probes << " probes, probe " << p;
            EXPECT_TRUE(origins.insert({first.x, first.y}).second) << probes << " probes, probe " << p;
        }
    }
    EXPECT_EQ(AtlasLayout::for_probes(7, 6).texel(4, 1, 2), glm::uvec2(1 * 8 + 1, 1 * 8 + 2));  // column 1, row 1 of 3
}

}  // namespace
}  // namespace xilight::gi
