// Triangle strips and fans as triangle lists (scene/primitive_modes.hpp).
#include "scene/primitive_modes.hpp"

#include <gtest/gtest.h>

namespace xilight::scene {
namespace {

using Indices = std::vector<std::uint32_t>;

TEST(PrimitiveModes, AStripAlternatesItsWindingBackToCounterClockwise) {
    EXPECT_EQ(triangle_list(PrimitiveMode::triangle_strip, {0, 1, 2, 3, 4}), (Indices{0, 1, 2, 2, 1, 3, 2, 3, 4}));
}

TEST(PrimitiveModes, AStripLeavesOutTheJoinsThatRepeatAVertex) {
    // Two strips joined by repeating 3 and 4: the four triangles between have no area.
    EXPECT_EQ(triangle_list(PrimitiveMode::triangle_strip, {0, 1, 2, 3, 3, 4, 4, 5, 6, 7}),
              (Indices{0, 1, 2, 2, 1, 3, 4, 5, 6, 6, 5, 7}));
}

TEST(PrimitiveModes, AFanTurnsAboutItsFirstVertex) {
    EXPECT_EQ(triangle_list(PrimitiveMode::triangle_fan, {7, 1, 2, 3}), (Indices{7, 1, 2, 7, 2, 3}));
}

TEST(PrimitiveModes, ShortSequencesAndLinesGiveNoTriangles) {
    EXPECT_TRUE(triangle_list(PrimitiveMode::triangle_strip, {0, 1}).empty());
    EXPECT_TRUE(triangle_list(PrimitiveMode::triangle_fan, {}).empty());
    EXPECT_TRUE(triangle_list(PrimitiveMode::lines, {0, 1, 2, 3}).empty());
    EXPECT_EQ(triangle_list(PrimitiveMode::triangles, {0, 1, 2}), (Indices{0, 1, 2}));
}

TEST(PrimitiveModes, OnlyGltfsSevenModesExist) {
    EXPECT_EQ(primitive_mode(5), PrimitiveMode::triangle_strip);
    EXPECT_FALSE(primitive_mode(7));
    EXPECT_FALSE(primitive_mode(-1));
    EXPECT_EQ(mode_name(PrimitiveMode::line_loop), "a line loop");
}

}  // namespace
}  // namespace xilight::scene
