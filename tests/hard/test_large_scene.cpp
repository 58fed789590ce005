// A directional light over a scene 100 times larger than the view (issue 13,
// scenes/hard/directional_large_ground.gltf): a unit box on a ground 200
// units across, the camera framing the box. One orthographic map fitted to
// the whole scene would give the box's shadow a few texels (5 x 6 at 1024,
// 45.7% of the shadow rendered lit); the light's cascades
// (render/cascades.hpp) give the slice of the view around the box its own.
#include "hard_case.hpp"

#include "ground_truth.hpp"

#include <algorithm>
#include <cmath>

namespace xilight::hard {
namespace {

constexpr std::size_t ground_primitive = 0, box_primitive = 1;  // make_hard_scenes.py

using LargeScene = HardCaseTest;

struct ShadowFootprint {
    float across = 0.0f, along = 0.0f;  // the box's extent in the map, in texels (map x and y)
    std::size_t texels = 0;             // texels whose centre's ray meets the box before the ground
};

// The box's shadow as the map sees it: a texel holds it when the light's ray
// through the texel's centre meets the box before the ground.
ShadowFootprint shadow_footprint(const scene::Scene& scene, const render::LightView& view) {
    // The layer that tests the box (a cascade's view is zoomed: its units are the map's texels times texel_size).
    const glm::mat4& layer = view.views.at(render::shadow_layer(view, glm::vec3(0.0f, 0.5f, 0.0f)).value());
    const glm::mat4 to_world = glm::inverse(layer);
    glm::vec2 lo(INFINITY), hi(-INFINITY);
    const glm::vec3 box_lo(-0.5f, 0.0f, -0.5f), box_hi(0.5f, 1.0f, 0.5f);
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner(i & 1 ? box_hi.x : box_lo.x, i & 2 ? box_hi.y : box_lo.y, i & 4 ? box_hi.z : box_lo.z);
        const glm::vec2 p = glm::vec2(layer * glm::vec4(corner, 1.0f));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    ShadowFootprint footprint;
    footprint.across = (hi.x - lo.x) / view.texel_size;
    footprint.along = (hi.y - lo.y) / view.texel_size;
    // Texel centres of the map lie at (i + 0.5) texels from its corner at -half.
    const float half = 0.5f * view.texel_size * float(view.map_size);
    const RayCaster caster(scene);
    const glm::dvec3 travel = glm::normalize(glm::dvec3(scene.lights.front().direction));
    const auto first = [&](float v) { return int(std::floor((v + half) / view.texel_size - 0.5f)); };
    for (int ty = first(lo.y) - 1; ty <= first(hi.y) + 1; ++ty) {
        for (int tx = first(lo.x) - 1; tx <= first(hi.x) + 1; ++tx) {
            const glm::vec2 centre(-half + (float(tx) + 0.5f) * view.texel_size,
                                   -half + (float(ty) + 0.5f) * view.texel_size);
            const glm::dvec3 origin = glm::dvec3(to_world * glm::vec4(centre, 0.0f, 1.0f));
            // Where the texel's ray meets the ground, and whether the box lies between.
            const glm::dvec3 on_ground = origin + travel * (-origin.y / travel.y);
            footprint.texels += caster.occluded(on_ground, on_ground - travel * 10.0, ground_primitive);
        }
    }
    return footprint;
}

void check_large_ground(std::uint32_t shadow_map) {
    HardCase ground("directional_large_ground map " + std::to_string(shadow_map),
                    load_scene("scenes/hard/directional_large_ground.gltf"), shadow_map);
    const render::LightView view = ground.light_view();
    ASSERT_TRUE(view.cascaded());
    const ShadowFootprint footprint = shadow_footprint(ground.scene(), view);
    const glm::vec3 box_centre(0.0f, 0.5f, 0.0f);
    ground.report(std::to_string(view.layers() - 1) + " cascades and the whole scene, " + std::to_string(view.map_size) +
                  " texels across; the box is tested in layer " +
                  std::to_string(render::shadow_layer(view, box_centre).value()) + ", 1 texel = " +
                  number("%.3g", render::world_texel_size(view, box_centre)) + " units (the whole scene's: " +
                  number("%.3g", view.texel_size) + "); the unit box's shadow spans " +
                  number("%.1f", footprint.across) + " x " + number("%.1f", footprint.along) + " texels, " +
                  std::to_string(footprint.texels) + " texels in all");

    // Every receiver pixel, the edge band included, and beyond it.
    const auto& truth = ground.truth();
    std::size_t receivers = 0, shadowed = 0, rendered_shadowed = 0, wrong = 0, wrong_on_box = 0, acne = 0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
        if (truth[i].kind != PixelKind::receiver) continue;
        ++receivers;
        const bool in_shadow = rgb(ground.hard(), i) != rgb(ground.phong(), i);
        shadowed += !truth[i].lit;
        rendered_shadowed += !truth[i].lit && in_shadow;
        if (in_shadow == !truth[i].lit) continue;
        ++wrong;
        acne += truth[i].lit;
        wrong_on_box += truth[i].primitive == box_primitive;
    }
    const ShadowErrors errors = ground.shadow_errors();
    ground.report("every receiver: " + errors.describe(edge_band_texels));
    ground.report("wrong pixels, edge band included: " + std::to_string(wrong) + " of " + std::to_string(receivers) +
                  " receiver pixels (" + number("%.2f", 100.0 * double(wrong) / double(receivers)) + "%; " +
                  std::to_string(wrong_on_box) + " on the box): acne " + std::to_string(acne) + ", leaks " +
                  std::to_string(wrong - acne) + " (" +
                  number("%.1f", 100.0 * double(wrong - acne) / double(std::max<std::size_t>(shadowed, 1))) +
                  "% of the shadow); " + std::to_string(rendered_shadowed) + " of the " + std::to_string(shadowed) +
                  " shadowed receiver pixels are rendered in shadow");

    EXPECT_GT(shadowed, 500u) << "the camera sees the box's shadow";
    EXPECT_GT(std::min(footprint.across, footprint.along), 25.0f) << "the box's cascade resolves its shadow";
    EXPECT_LT(double(wrong - acne), 0.05 * double(shadowed)) << "at most 5% of the shadow rendered lit";
    EXPECT_EQ(errors.acne + errors.leaks, 0u) << "away from the shadow's edges every pixel is right";
    // No NaN, Inf or negative value; xi within [0, 1] (seed's default radius,
    // 5% of the ground, is 10 units: every sample of the box's shadow lands
    // in the light, xi = 1); seed with r = 0 is hard.
    ground.expect_common_properties();
}

TEST_F(LargeScene, DirectionalLightOverAGround100TimesTheView) {
    check_large_ground(1024);
    check_large_ground(2048);  // xilight's default --shadow-map
}

}  // namespace
}  // namespace xilight::hard
