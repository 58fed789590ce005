// The capture: what probes see, where they are moved, which are switched off,
// and which probes light each point (never one behind a wall).
#include "gi/probe_capture.hpp"
#include "gi/probe_weights.hpp"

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
    const ProbeCapture c = capture_probes(build_scene_bvh(s, lights), grid, 128);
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
    const ProbeCapture c = capture_probes(build_scene_bvh(s, std::vector<bool>(2, false)), fit_probe_grid(s.bounds.min, s.bounds.max, 8), 128);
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
        const ProbeCapture c = capture_probes(build_scene_bvh(s, std::vector<bool>{false, false, lamp_is_direct}), grid, 256);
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
    const ProbeCapture a = capture_probes(build_scene_bvh(s, std::vector<bool>(3, false)), grid, 64);
    const ProbeCapture b = capture_probes(build_scene_bvh(s, std::vector<bool>(3, false)), grid, 64);
    ASSERT_EQ(a.hits.size(), b.hits.size());
    EXPECT_EQ(std::memcmp(a.hits.data(), b.hits.data(), a.hits.size() * sizeof(ProbeRayHit)), 0);
    EXPECT_EQ(std::memcmp(a.probes.data(), b.probes.data(), a.probes.size() * sizeof(glm::vec4)), 0);
}

// Two rooms side by side behind a wall 0.01 thick, a hundredth of the probe
// spacing: a point in one room is lit only by the probes in it, however close
// those in the other room are, and a point in a slot that hides every probe
// of its cell takes the cell in front of it.
scene::Scene two_rooms(float wall) {
    scene::Scene s;
    s.materials = {{.name = "wall", .base_color = glm::vec3(0.5f)}};
    s.primitives.push_back(box({0, 0, 0}, {4, 2, 2}, true, 0));
    s.primitives.push_back(box({2.0f - wall / 2, 0, 0}, {2.0f + wall / 2, 2, 2}, false, 0));
    s.bounds = {{0, 0, 0}, {4, 2, 2}};
    return s;
}

ProbeGrid two_rooms_grid() {
    ProbeGrid grid;  // probes at x = 1.5, 2.5 beside the wall (and 0.5, 3.5), y and z = 0.5, 1.5
    grid.counts = glm::uvec3(4, 2, 2);
    grid.spacing = glm::vec3(1.0f);
    grid.origin = glm::vec3(0.5f);
    return grid;
}

TEST(ProbeWeights, APointNeverTakesAProbeBehindAWall) {
    const scene::Scene s = two_rooms(0.01f);
    const SceneBvh traced = build_scene_bvh(s, {false, false});
    const ProbeCapture c = capture_probes(traced, two_rooms_grid(), 64);
    ASSERT_EQ(c.active, 16u);
    // On the wall's left face, between the probes at x = 1.5 and 2.5: the
    // cell's four on the right, 0.505 away, are behind the wall.
    for (float y : {0.3f, 1.0f, 1.7f}) {
        const glm::vec3 p(1.995f, y, 1.0f), n(-1, 0, 0), v = glm::normalize(glm::vec3(-1, 0, 0.3f));
        const ProbeWeights w = probe_weights(c, traced.bvh, p, n, v, 5.0f, 0.2f);
        float left = 0.0f, right = 0.0f;
        for (int i = 0; i < 8; ++i) (c.probes[w.probes[i]].x < 2.0f ? left : right) += w.weights[i];
        EXPECT_NEAR(left, 1.0f, 1e-5f) << "y " << y;
        EXPECT_EQ(right, 0.0f) << "y " << y;
    }
    // Without the wall the same point takes both sides.
    scene::Scene open = two_rooms(0.01f);
    open.primitives.pop_back();
    const SceneBvh open_traced = build_scene_bvh(open, {false});
    const ProbeCapture o = capture_probes(open_traced, two_rooms_grid(), 64);
    const ProbeWeights w = probe_weights(o, open_traced.bvh, {1.995f, 1.0f, 1.0f}, {0, 1, 0}, {0, 1, 0}, 5.0f, 0.2f);
    float right = 0.0f;
    for (int i = 0; i < 8; ++i) right += o.probes[w.probes[i]].x > 2.0f ? w.weights[i] : 0.0f;
    EXPECT_GT(right, 0.2f);
}

TEST(ProbeWeights, EveryHitIsLitFromItsOwnSideOfTheWall) {
    const scene::Scene s = two_rooms(0.01f);
    const SceneBvh traced = build_scene_bvh(s, {false, false});
    const ProbeCapture c = capture_probes(traced, two_rooms_grid(), 128);
    const std::vector<ProbeWeights> weights = hit_weights(c, traced.bvh, 0.2f);
    std::size_t checked = 0;
    for (std::size_t h = 0; h < c.hits.size(); ++h) {
        const glm::vec4 x = c.hits[h].position;
        if (x.w < 0.0f || c.hits[h].normal.w == 0.0f) continue;
        const bool left = c.probes[h / c.directions.size()].x < 2.0f;
        float sum = 0.0f;
        for (int i = 0; i < 8; ++i) {
            sum += weights[h].weights[i];
            if (weights[h].weights[i] > 0.0f) {
                EXPECT_EQ(c.probes[weights[h].probes[i]].x < 2.0f, left) << "hit " << h;
            }
        }
        EXPECT_NEAR(sum, 1.0f, 1e-5f) << "hit " << h;
        ++checked;
    }
    EXPECT_GT(checked, 1000u);
}

TEST(ProbeWeights, BesideAWallCloseToAProbeLayerThePointTakesTheRingOnItsSide) {
    // The wall 0.1 from the layer of probes at x = 2.5: a floor point just
    // left of it weighs those probes (behind the wall) 0.9 and its own side's
    // 0.1, too little to trust; the ring of cells around holds its side's
    // probes at x = 0.5 and 1.5, and it takes those alone.
    scene::Scene s;
    s.materials = {{.name = "wall", .base_color = glm::vec3(0.5f)}};
    s.primitives.push_back(box({0, 0, 0}, {4, 2, 2}, true, 0));
    s.primitives.push_back(box({2.395f, 0, 0}, {2.4f, 2, 2}, false, 0));
    s.bounds = {{0, 0, 0}, {4, 2, 2}};
    const SceneBvh traced = build_scene_bvh(s, {false, false});
    const ProbeCapture c = capture_probes(traced, two_rooms_grid(), 64);
    const ProbeWeights w = probe_weights(c, traced.bvh, {2.39f, 0.0f, 1.0f}, {0, 1, 0}, {0, 1, 0}, 5.0f, 0.05f);
    float left = 0.0f, right = 0.0f;
    for (int i = 0; i < 8; ++i) (c.probes[w.probes[i]].x < 2.4f ? left : right) += w.weights[i];
    EXPECT_NEAR(left, 1.0f, 1e-5f);
    EXPECT_EQ(right, 0.0f);
}

TEST(ProbeWeights, APointThatSeesNoProbeNearbyTakesItsCell) {
    // A slot 0.1 wide and 1.4 deep between two blocks, open at the top: a
    // point at its bottom sees no probe of its cell or the ring around it.
    scene::Scene s;
    s.materials = {{.name = "wall", .base_color = glm::vec3(0.5f)}};
    s.primitives.push_back(box({0, 0, 0}, {4, 4, 4}, true, 0));
    s.primitives.push_back(box({0.2f, 0.2f, 0.2f}, {1.95f, 1.6f, 3.8f}, false, 0));
    s.primitives.push_back(box({2.05f, 0.2f, 0.2f}, {3.8f, 1.6f, 3.8f}, false, 0));
    s.bounds = {{0, 0, 0}, {4, 4, 4}};
    const SceneBvh traced = build_scene_bvh(s, {false, false, false});
    ProbeGrid grid;
    grid.counts = glm::uvec3(4);
    grid.spacing = glm::vec3(1.0f);
    grid.origin = glm::vec3(0.5f);
    const ProbeCapture c = capture_probes(traced, grid, 64);
    const ProbeWeights w = probe_weights(c, traced.bvh, {2.0f, 0.2f, 2.0f}, {0, 1, 0}, {0, 1, 0}, 10.0f, 0.05f);
    float sum = 0.0f;
    for (int i = 0; i < 8; ++i) sum += w.weights[i];
    EXPECT_NEAR(sum, 1.0f, 1e-5f);
}

}  // namespace
}  // namespace xilight::gi
