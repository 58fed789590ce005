// Occluders the two culled maps handle differently: a thin closed wall (both
// maps see it, the midpoint lies 0.25 units inside it) and lone single-sided
// quads (only one map sees each; the front-face-culled map sees nothing of
// the one facing the light). Neither may let light through.
#include "hard_case.hpp"

namespace xilight::hard {
namespace {

constexpr std::size_t floor_primitive = 0;  // mesh order in scripts/make_hard_scenes.py

using Occluders = HardCaseTest;

void check_thin_wall(std::uint32_t shadow_map) {
    HardCase wall("thin_wall map " + std::to_string(shadow_map), load_scene("scenes/hard/thin_wall.gltf"), shadow_map);
    const render::LightView view = wall.light_view();
    // The wall's face towards the light is 4 units from it.
    wall.report("the 0.5-unit wall is " + number("%.1f", 0.5f / (view.texel_size * 4.0f)) +
                " texels thick where the light meets it");
    const ShadowErrors errors = wall.shadow_errors();
    wall.report("every receiver: " + errors.describe(edge_band_texels) + " (limits 0 and 0)");
    EXPECT_GT(errors.shadowed, 1000u) << "the floor behind the wall is in its shadow";
    EXPECT_EQ(errors.leaks, 0u);
    EXPECT_EQ(errors.acne, 0u);
    wall.expect_common_properties();
}

TEST_F(Occluders, ThinWall) { check_thin_wall(1024); }

// 16 texels: the wall is thinner than one texel of the map.
TEST_F(Occluders, ThinWallThinnerThanATexel) { check_thin_wall(16); }

// The quad facing the light hangs over x < 0, the one facing away over x > 0;
// each one's shadow falls on its own half of the floor.
TEST_F(Occluders, LoneSingleSidedQuads) {
    HardCase quads("lone_quad", load_scene("scenes/hard/lone_quad.gltf"));
    for (const bool facing_light : {true, false}) {
        const ShadowErrors errors = quads.shadow_errors(edge_band_texels, [facing_light](const PixelTruth& pixel) {
            return pixel.primitive == floor_primitive && (pixel.position.x < 0.0f) == facing_light;
        });
        const std::string which = facing_light ? "quad facing the light" : "quad facing away from the light";
        quads.report("floor under the " + which + ": " + errors.describe(edge_band_texels) + " (limits 0 and 0)");
        EXPECT_GT(errors.shadowed, 500u) << which << " casts a shadow";
        EXPECT_EQ(errors.leaks, 0u) << which;
        EXPECT_EQ(errors.acne, 0u) << which;
    }
    quads.expect_common_properties();
}

// A closed room of separate single-sided quads lit by a sun outside its
// window: from the sun every wall is seen from behind. Its seams stay dark
// and the window's patch is lit, without acne. test_seams.cpp checks the
// seams of every such room at every multisampling level.
TEST_F(Occluders, ARoomOfQuadsLitThroughItsWindow) {
    HardCase room("box_sun", load_scene("scenes/seams/box_sun.gltf"), 2048);
    const ShadowErrors errors = room.shadow_errors();
    room.report("every receiver: " + errors.describe(edge_band_texels) + " (limits 0 and 0)");
    EXPECT_GT(errors.lit, 300u) << "the sun's patch through the window";
    EXPECT_GT(errors.shadowed, 5000u);
    EXPECT_EQ(errors.leaks, 0u);
    EXPECT_EQ(errors.acne, 0u);
    room.expect_common_properties();
}

}  // namespace
}  // namespace xilight::hard
