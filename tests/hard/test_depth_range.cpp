// A light frustum that must span a far/near ratio above 1e5: a tiny cube and
// plate a few thousandths of a unit below a point light, a floor and a box a
// hundred units below it. The shadow test must hold at both ends: the near
// occluders must not be clipped away (their shadow covers the middle of the
// floor), and depth precision at the far end must not turn into acne.
#include "hard_case.hpp"

namespace xilight::hard {
namespace {

// Mesh order in scripts/make_hard_scenes.py.
constexpr std::size_t near_plate = 1;
constexpr std::size_t far_floor = 2;

constexpr float required_ratio = 1e5f;

using DepthRange = HardCaseTest;

TEST_F(DepthRange, FarEnd) {
    HardCase far("depth_range far", load_scene("scenes/hard/depth_range.gltf"));
    const render::LightView view = far.light_view();
    far.report("light frustum: near " + number("%.3g", view.near) + ", far " + number("%.3g", view.far) +
               ", far/near " + number("%.3g", view.far / view.near) + " (limit: at least 1e5)");
    EXPECT_GE(view.far / view.near, required_ratio) << "the near plane must keep the near occluders";

    const ShadowErrors floor = far.shadow_errors(edge_band_texels, on_primitive(far_floor));
    far.report("floor 100 units below the light: " + floor.describe(edge_band_texels) + " (limits 0 and 0)");
    EXPECT_GT(floor.shadowed, 500u) << "the near plate's shadow covers the middle of the floor";
    EXPECT_GT(floor.lit, 1000u);
    EXPECT_EQ(floor.leaks, 0u);
    EXPECT_EQ(floor.acne, 0u);
    const ShadowErrors everything = far.shadow_errors();
    far.report("every receiver: " + everything.describe(edge_band_texels));
    EXPECT_EQ(everything.leaks + everything.acne, 0u);
    far.expect_common_properties();
}

TEST_F(DepthRange, NearEnd) {
    scene::Scene scene = load_scene("scenes/hard/depth_range.gltf");
    // A second camera, 2e-3 units from the plate, looking at the cube's shadow on it.
    scene.camera.position = {6e-4f, -1.9e-3f, 9e-4f};
    scene.camera.forward = glm::normalize(glm::vec3(0.0f, -3e-3f, 0.0f) - scene.camera.position);
    scene.camera.up = glm::normalize(glm::vec3(0.0f, 1.0f, 0.0f) - scene.camera.forward.y * scene.camera.forward);
    scene.camera.znear = 1e-5f;
    scene.camera.zfar = 1.0f;
    HardCase near("depth_range near", std::move(scene));

    const ShadowErrors plate = near.shadow_errors(edge_band_texels, on_primitive(near_plate));
    near.report("plate 3e-3 below the light: " + plate.describe(edge_band_texels) + " (limits 0 and 0)");
    EXPECT_GT(plate.shadowed, 100u) << "the cube 1.5e-3 below the light shadows the plate";
    EXPECT_GT(plate.lit, 1000u);
    EXPECT_EQ(plate.leaks, 0u);
    EXPECT_EQ(plate.acne, 0u);
    near.expect_common_properties();
}

}  // namespace
}  // namespace xilight::hard
