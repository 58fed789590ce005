// Fitting the probe grid to a scene's bounds.
#include "gi/probe_grid.hpp"

#include <gtest/gtest.h>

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

TEST(ProbeGrid, IndicesAndCellsRoundTrip) {
    const ProbeGrid g = fit_probe_grid({0, 0, 0}, {3, 5, 7}, 300);
    for (std::uint32_t i = 0; i < g.probe_count(); ++i) EXPECT_EQ(g.index(g.cell(i)), i);
}

}  // namespace
}  // namespace xilight::gi
