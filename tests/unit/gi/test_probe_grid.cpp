// Fitting the probe grid to a scene's bounds.
#include "gi/probe_grid.hpp"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace xilight::gi {
namespace {

TEST(ProbeGrid, ACubeGetsEqualCountsWithinTheBudget) {
    const ProbeGrid g = fit_probe_grid({0, 0, 0}, {10, 10, 10}, 512);
    EXPECT_EQ(g.counts, glm::uvec3(8));
    EXPECT_LE(g.probe_count(), 512u);
    // Probes at cell centres: half a cell in from every wall.
    EXPECT_NEAR(g.origin.x, 10.0f / 16.0f, 1e-5f);
    EXPECT_NEAR(g.position(g.counts - 1u).z, 10.0f - 10.0f / 16.0f, 1e-4f);
}

TEST(ProbeGrid, CellsStayNearlyCubicOnLongScenes) {
    const ProbeGrid g = fit_probe_grid({0, 0, 0}, {40, 10, 10}, 512);
    EXPECT_LE(g.probe_count(), 512u);
    EXPECT_GT(g.counts.x, 3 * g.counts.y);
    EXPECT_NEAR(g.spacing.x / g.spacing.y, 1.0f, 0.35f);
}

TEST(ProbeGrid, FlatScenesGetProbesAboveAndBelowThePlane) {
    const ProbeGrid g = fit_probe_grid({-5, 0, -5}, {5, 0, 5}, 200);
    EXPECT_GE(g.counts.y, 2u);
    const float lowest = g.origin.y, highest = g.position(g.counts - 1u).y;
    EXPECT_LT(lowest, -0.2f);  // a tenth of the 10-unit ground across, centred on it
    EXPECT_GT(highest, 0.2f);
    EXPECT_NEAR(lowest + highest, 0.0f, 1e-5f);
}

TEST(ProbeGrid, ALongLowBuildingKeepsItsProbesBetweenFloorAndCeiling) {
    // 50 long, 3.6 high (floor and ceiling slabs 0.3 thick), 12.6 deep: a
    // tenth of the length would stretch the height to 5 and put the outer
    // layers of probes in the slabs.
    const ProbeGrid g = fit_probe_grid({-0.3f, -0.3f, -0.3f}, {50.3f, 3.3f, 12.3f}, 512);
    EXPECT_LE(g.probe_count(), 512u);
    for (std::uint32_t y = 0; y < g.counts.y; ++y) {
        const float height = g.position({0, y, 0}).y;
        EXPECT_GT(height, 0.0f) << "layer " << y;
        EXPECT_LT(height, 3.0f) << "layer " << y;
    }
}

TEST(ProbeGrid, AnExplicitSpacingAndItsLimits) {
    const ProbeGrid g = fit_probe_grid({0, 0, 0}, {4, 2, 1}, 0, 0.5f);
    EXPECT_EQ(g.counts, glm::uvec3(8, 4, 2));
    EXPECT_THROW(fit_probe_grid({0, 0, 0}, {100, 100, 100}, 0, 0.5f), std::invalid_argument);  // 8e6 probes
    EXPECT_THROW(fit_probe_grid({0, 0, 0}, {1, 1, 1}, 0, -1.0f), std::invalid_argument);
    EXPECT_THROW(fit_probe_grid({1, 1, 1}, {1, 1, 1}, 64), std::invalid_argument);
    EXPECT_THROW(fit_probe_grid({0, 0, 0}, {1, 1, 1}, 4), std::invalid_argument);
}

// The six faces of the box lo..hi as triangles, facing out (or in).
std::vector<Triangle> box_faces(glm::vec3 lo, glm::vec3 hi, bool inward) {
    std::vector<Triangle> faces;
    for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        for (const float side : {-1.0f, 1.0f}) {
            glm::vec3 corner[4];
            for (int k = 0; k < 4; ++k) {
                corner[k][axis] = side < 0.0f ? lo[axis] : hi[axis];
                corner[k][u] = (k == 1 || k == 2) ? hi[u] : lo[u];
                corner[k][v] = (k >= 2) ? hi[v] : lo[v];
            }
            // Counter-clockwise seen from +axis with (u, v); flipped where the face must look the other way.
            const bool flip = (side < 0.0f) != inward;
            if (flip) std::swap(corner[1], corner[3]);
            faces.push_back({corner[0], corner[1], corner[2]});
            faces.push_back({corner[0], corner[2], corner[3]});
        }
    }
    return faces;
}

TEST(ProbeGrid, AModelSeenFromOutsideGetsALayerOfProbesBeyondEachSideTheCameraSees) {
    const ProbeGrid g = fit_probe_grid({0, 0, 0}, {10, 10, 10}, 512);
    const std::vector<Triangle> solid = box_faces({0, 0, 0}, {10, 10, 10}, false);
    // The camera above and beyond +x: the top and the +x side face it, beyond the outer probes.
    const ProbeGrid seen = with_outer_layers(g, solid, {30, 20, 5});
    EXPECT_EQ(seen.counts, g.counts + glm::uvec3(1, 1, 0));
    EXPECT_EQ(seen.origin, g.origin);  // nothing added on the low sides
    EXPECT_GT(seen.position(seen.counts - 1u).y, 10.0f);  // the new layer stands outside the top
    // Every probe of the grid stays where it was.
    EXPECT_EQ(seen.position({3, 4, 5}), g.position({3, 4, 5}));
    const ProbeGrid below = with_outer_layers(g, solid, {5, -20, -30});
    EXPECT_EQ(below.counts, g.counts + glm::uvec3(0, 1, 1));
    EXPECT_EQ(below.position({0, 1, 1}), g.position({0, 0, 0}));
}

TEST(ProbeGrid, ARoomOrACameraInsideGetsNoOuterLayer) {
    const ProbeGrid g = fit_probe_grid({0, 0, 0}, {10, 10, 10}, 512);
    // A room's walls face in, whoever looks.
    EXPECT_EQ(with_outer_layers(g, box_faces({0, 0, 0}, {10, 10, 10}, true), {30, 20, 5}).counts, g.counts);
    // A building's outer walls face out, but a camera inside does not see them.
    EXPECT_EQ(with_outer_layers(g, box_faces({0, 0, 0}, {10, 10, 10}, false), {5, 5, 5}).counts, g.counts);
    // A sliver beyond the outer layer (a hundredth of a side's area or less) does not pay for a layer.
    EXPECT_EQ(with_outer_layers(g, box_faces({9.5f, 9.7f, 5.0f}, {9.9f, 9.9f, 5.5f}, false), {30, 20, 5}).counts,
              g.counts);
    // No layer beyond the largest grid the renderer accepts.
    const ProbeGrid full = fit_probe_grid({0, 0, 0}, {32, 32, 32}, 0, 1.0f);
    ASSERT_EQ(full.probe_count(), max_probes);
    EXPECT_EQ(with_outer_layers(full, box_faces({0, 0, 0}, {32, 32, 32}, false), {50, 50, 50}).counts, full.counts);
}

TEST(ProbeGrid, IndicesAndCellsRoundTrip) {
    const ProbeGrid g = fit_probe_grid({0, 0, 0}, {3, 5, 7}, 300);
    for (std::uint32_t i = 0; i < g.probe_count(); ++i) EXPECT_EQ(g.index(g.cell(i)), i);
}

}  // namespace
}  // namespace xilight::gi
