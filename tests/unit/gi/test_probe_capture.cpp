// The capture: what probes see, where they are moved, which are switched off,
// and the depth moments built from it.
#include "gi/depth_moments.hpp"
#include "gi/probe_capture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace xilight::gi {
namespace {

// An axis-aligned box of 12 triangles; `inward` faces it inside (a room),
// else outside (a solid block).
scene::Primitive box(glm::vec3 lo, glm::vec3 hi, bool inward, std::uint32_t material) {
    scene::Primitive p;
    p.material = material;
    const glm::vec3 c[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                            {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
    // Quads counter-clockwise seen from outside.
    const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};
    for (const auto& q : quads) {
        const glm::vec3 n = glm::normalize(glm::cross(c[q[1]] - c[q[0]], c[q[2]] - c[q[0]])) * (inward ? -1.0f : 1.0f);
        const auto base = static_cast<std::uint32_t>(p.vertices.size());
        for (int k = 0; k < 4; ++k) p.vertices.push_back({c[q[k]], n});
        const std::uint32_t outward[6] = {0, 1, 2, 0, 2, 3}, reversed[6] = {0, 2, 1, 0, 3, 2};
        for (std::uint32_t i : (inward ? reversed : outward)) p.indices.push_back(base + i);
    }
    return p;
}

scene::Scene room_with_block() {
    scene::Scene s;
    s.materials = {{.name = "wall", .base_color = glm::vec3(0.5f)},
                   {.name = "lamp", .base_color = glm::vec3(0.8f), .emission = glm::vec3(3.0f)}};
    s.primitives.push_back(box({0, 0, 0}, {4, 4, 4}, true, 0));
    s.primitives.push_back(box({0.05f, 0.05f, 0.05f}, {1.95f, 1.95f, 1.95f}, false, 0));  // around the probe at (1, 1, 1)
    s.primitives.push_back(box({2.5f, 2.5f, 2.5f}, {2.7f, 2.7f, 2.7f}, false, 1));  // a small emitter
    s.bounds = {{0, 0, 0}, {4, 4, 4}};
    return s;
}

TEST(ProbeCapture, ProbesInsideGeometryAreMovedOutOrSwitchedOff) {
    const scene::Scene s = room_with_block();
    const ProbeGrid grid = fit_probe_grid(s.bounds.min, s.bounds.max, 8);  // probes at 1 and 3 on each axis
    ASSERT_EQ(grid.counts, glm::uvec3(2));
    const std::vector<bool> lights = {false, false, false};
    const ProbeCapture c = capture_probes(s, grid, 128, lights);
    ASSERT_EQ(c.probes.size(), 8u);
    ASSERT_EQ(c.hits.size(), 8u * 128u);
    // The probe at (1, 1, 1) is inside the block, whose nearest face is 0.95
    // away: more than 45% of a cell (2), so it cannot leave and is switched off.
    EXPECT_EQ(c.probes[0].w, 0.0f);
    EXPECT_EQ(c.active, 7u);
    for (std::uint32_t p = 1; p < 8; ++p) {
        EXPECT_EQ(c.probes[p].w, 1.0f) << "probe " << p;
        for (std::uint32_t r = 0; r < 128; ++r) {
            const ProbeRayHit& h = c.hits[p * 128 + r];
            ASSERT_GE(h.position.w, 0.0f) << "a closed room: every ray hits";
            EXPECT_EQ(h.normal.w, 1.0f) << "the room and blocks face the probes";
            EXPECT_LT(glm::dot(glm::vec3(h.normal), c.directions[r]), 0.0f);
            EXPECT_NEAR(glm::distance(glm::vec3(h.position), glm::vec3(c.probes[p])), std::min(h.position.w, 1e9f), 1e-3f);
        }
    }
}

TEST(ProbeCapture, AProbeJustInsideASolidIsMovedOut) {
    scene::Scene s;
    s.materials = {{.name = "wall", .base_color = glm::vec3(0.5f)}};
    s.primitives.push_back(box({0, 0, 0}, {4, 4, 4}, true, 0));
    s.primitives.push_back(box({0.9f, -0.5f, -0.5f}, {5.0f, 5.0f, 1.1f}, false, 0));  // a slab the probes at z = 1 sit in
    s.bounds = {{0, 0, 0}, {4, 4, 4}};
    const ProbeCapture c = capture_probes(s, fit_probe_grid(s.bounds.min, s.bounds.max, 8), 128, std::vector<bool>(2, false));
    // Probe (1, 1, 1): 0.1 below the slab's top at z = 1.1, moved above it.
    EXPECT_GE(c.relocated, 1u);
    EXPECT_EQ(c.probes[0].w, 1.0f);
    EXPECT_GT(c.probes[0].z, 1.1f);
    EXPECT_LT(glm::distance(glm::vec3(c.probes[0]), glm::vec3(1, 1, 1)), 0.9f);
}

TEST(ProbeCapture, DirectLightsAreNotSeenTwiceOtherEmittersAre) {
    const scene::Scene s = room_with_block();
    const ProbeGrid grid = fit_probe_grid(s.bounds.min, s.bounds.max, 8);
    auto emission_seen = [&](bool lamp_is_direct) {
        const ProbeCapture c = capture_probes(s, grid, 256, std::vector<bool>{false, false, lamp_is_direct});
        glm::vec3 total(0.0f);
        for (const ProbeRayHit& h : c.hits) total += glm::vec3(h.emission);
        return total.x;
    };
    EXPECT_GT(emission_seen(false), 0.0f);
    EXPECT_EQ(emission_seen(true), 0.0f);
}

TEST(ProbeCapture, TheSameSceneGivesTheSameBits) {
    const scene::Scene s = room_with_block();
    const ProbeGrid grid = fit_probe_grid(s.bounds.min, s.bounds.max, 64);
    const ProbeCapture a = capture_probes(s, grid, 64, std::vector<bool>(3, false));
    const ProbeCapture b = capture_probes(s, grid, 64, std::vector<bool>(3, false));
    ASSERT_EQ(a.hits.size(), b.hits.size());
    EXPECT_EQ(std::memcmp(a.hits.data(), b.hits.data(), a.hits.size() * sizeof(ProbeRayHit)), 0);
    EXPECT_EQ(std::memcmp(a.probes.data(), b.probes.data(), a.probes.size() * sizeof(glm::vec4)), 0);
}

TEST(DepthMoments, ACentredProbeSeesTheWallsAtTheirDistance) {
    scene::Scene s;
    s.materials = {{.name = "wall", .base_color = glm::vec3(0.5f)}};
    s.primitives.push_back(box({0, 0, 0}, {2, 2, 2}, true, 0));
    s.bounds = {{0, 0, 0}, {2, 2, 2}};
    ProbeGrid grid;  // one cell: the probe at the centre, 1 from every wall
    grid.counts = glm::uvec3(1);
    grid.spacing = glm::vec3(2.0f);
    grid.origin = glm::vec3(1.0f);
    const ProbeCapture c = capture_probes(s, grid, 256, std::vector<bool>{false});
    const DepthMoments m = depth_moments(c, 16);
    ASSERT_EQ(m.layout.width(), 18u);
    ASSERT_EQ(m.texels.size(), 18u * 18u);
    for (std::uint32_t y = 0; y < 18; ++y) {
        for (std::uint32_t x = 0; x < 18; ++x) {
            const glm::vec2 moment = m.texels[y * 18 + x];
            // Towards a face centre the wall is 1 away, towards a corner sqrt(3).
            EXPECT_GE(moment.x, 0.99f);
            EXPECT_LE(moment.x, 1.75f);
            EXPECT_GE(moment.y, moment.x * moment.x - 1e-4f);  // a variance is never negative
        }
    }
    // The texel facing +z straight on (the centre of the tile) reads about 1.
    EXPECT_NEAR(m.texels[9 * 18 + 9].x, 1.0f, 0.03f);
}

}  // namespace
}  // namespace xilight::gi
