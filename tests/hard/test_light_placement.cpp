// Lights placed where frustum fitting is hard: inside a closed box, touching
// a surface, in the plane of a receiver; and scenes without a light or a
// camera, where the loader's defaults apply.
#include "hard_case.hpp"

#include <cmath>

namespace xilight::hard {
namespace {

// Whether a point lies inside the light's (perspective) shadow frustum.
bool inside_frustum(const render::LightView& view, glm::vec3 p) {
    const glm::vec3 v = glm::vec3(view.view * glm::vec4(p, 1.0f));
    const float z = -v.z, tan_half = 1.0f / view.proj[0][0];
    return z >= view.near && z <= view.far && std::abs(v.x) <= tan_half * z && std::abs(v.y) <= tan_half * z;
}

void expect_everything_in_shadow(HardCase& scene_case) {
    const ShadowErrors errors = scene_case.shadow_errors();
    scene_case.report("every receiver: " + errors.describe(edge_band_texels) + " (limits 0 and 0)");
    EXPECT_EQ(errors.lit, 0u) << "the scene has no lit point";
    EXPECT_GT(errors.shadowed, 2000u) << "the camera sees surfaces facing the light";
    EXPECT_EQ(errors.leaks, 0u);
}

using LightPlacement = HardCaseTest;

// The spot's cone (75 degrees) lies within what one perspective map covers.
TEST_F(LightPlacement, SpotLightInsideAClosedBox) {
    HardCase box("light_in_box", load_scene("scenes/hard/light_in_box.gltf"));
    expect_everything_in_shadow(box);
    box.expect_common_properties();
}

// A point light shines everywhere, but its one shadow map covers at most 80
// degrees around its axis: beyond, points count as lit (docs/method.md).
// Inside the frustum the test must still be right.
TEST_F(LightPlacement, PointLightInsideAClosedBoxIsShadowedWithinItsFrustum) {
    scene::Scene scene = load_scene("scenes/hard/light_in_box.gltf");
    scene.lights.front().type = scene::LightType::point;
    HardCase box("light_in_box as a point light", std::move(scene));
    const render::LightView view = box.light_view();
    std::size_t inside = 0, outside = 0, leaks_inside = 0, leaks_outside = 0;
    const auto& truth = box.truth();
    for (std::size_t i = 0; i < truth.size(); ++i) {
        if (truth[i].kind != PixelKind::receiver || truth[i].edge_texels <= edge_band_texels) continue;
        const bool in = inside_frustum(view, truth[i].position);
        const bool leak = rgb(box.hard(), i) == rgb(box.phong(), i);
        (in ? inside : outside)++;
        if (leak) (in ? leaks_inside : leaks_outside)++;
    }
    box.report("shadowed receivers inside the frustum: " + std::to_string(inside) + ", leaks " +
               std::to_string(leaks_inside) + " (limit 0); outside it (lit by design): " + std::to_string(outside) +
               ", of which rendered lit " + std::to_string(leaks_outside));
    EXPECT_GT(inside, 2000u);
    EXPECT_EQ(leaks_inside, 0u);
    box.expect_common_properties();
}

// What the one map cannot shadow is said, not left for the user to find: the
// renderer notes the point light's vertices outside its frustum; the spot
// light, whose cone the map covers, gets no such note.
TEST_F(LightPlacement, APointLightSaysWhatItsMapCannotShadow) {
    const std::size_t messages_before = device()->validation_messages();
    const auto unshadowed_note = [&](scene::LightType type) {
        scene::Scene scene = load_scene("scenes/hard/light_in_box.gltf");
        scene.lights.front().type = type;
        render::RenderSettings settings;
        settings.technique = render::Technique::hard;
        settings.indirect = render::Indirect::none;
        settings.size = {8, 8};
        settings.shadow_map = 64;
        const render::Renderer renderer(*device(), scene, settings);
        for (const std::string& note : renderer.notes()) {
            if (note.find("where its light casts no shadow") != std::string::npos) return note;
        }
        return std::string();
    };
    const std::string point = unshadowed_note(scene::LightType::point);
    std::printf("[light_in_box as a point light] note: %s\n", point.empty() ? "(none)" : point.c_str());
    EXPECT_NE(point, "");
    EXPECT_EQ(unshadowed_note(scene::LightType::spot), "");
    EXPECT_EQ(device()->validation_messages(), messages_before) << "the validation layers reported messages";
}

// The light sits on the box's top face: every ray from it downwards runs
// through the box, so the floor is in shadow everywhere.
TEST_F(LightPlacement, LightTouchingGeometry) {
    HardCase touching("light_touching", load_scene("scenes/hard/light_touching.gltf"));
    const render::LightView view = touching.light_view();
    touching.report("light frustum near " + number("%.3g", view.near) + ", far " + number("%.3g", view.far) +
                    " (a vertex-based near plane was 0.5 and clipped the box's sides)");
    expect_everything_in_shadow(touching);
    touching.expect_common_properties();
}

// The light lies in the floor's plane: the floor gets no direct light at all
// (no NaN from the zero cosine), the wall behind the box gets its shadow.
TEST_F(LightPlacement, ReceiverCoplanarWithTheLight) {
    HardCase coplanar("coplanar_receiver", load_scene("scenes/hard/coplanar_receiver.gltf"));
    constexpr std::size_t floor = 0, wall = 1;
    std::size_t floor_pixels = 0, floor_lit = 0;
    const auto& truth = coplanar.truth();
    for (std::size_t i = 0; i < truth.size(); ++i) {
        if (truth[i].primitive != floor || truth[i].kind == PixelKind::background ||
            truth[i].kind == PixelKind::silhouette) {
            continue;
        }
        ++floor_pixels;
        floor_lit += rgb(coplanar.phong(), i) != glm::vec3(0.0f);
    }
    coplanar.report("floor pixels with direct light: " + std::to_string(floor_lit) + " of " +
                    std::to_string(floor_pixels) + " (limit 0)");
    EXPECT_GT(floor_pixels, 2000u);
    EXPECT_EQ(floor_lit, 0u);
    const ShadowErrors errors = coplanar.shadow_errors(edge_band_texels, on_primitive(wall));
    coplanar.report("wall: " + errors.describe(edge_band_texels) + " (limits 0 and 0)");
    EXPECT_GT(errors.shadowed, 200u) << "the box shadows the wall";
    EXPECT_EQ(errors.leaks + errors.acne, 0u);
    coplanar.expect_common_properties();
}

TEST_F(LightPlacement, NoLightUsesTheDefaultLight) {
    HardCase defaults("no_light", load_scene("scenes/hard/no_light.gltf"));
    EXPECT_TRUE(has_warning(defaults.scene(), "no light"));
    ASSERT_TRUE(defaults.scene().lights.front().is_default);
    const ShadowErrors errors = defaults.shadow_errors();
    defaults.report("default light: " + errors.describe(edge_band_texels) + " (limits 0 and 0)");
    EXPECT_GT(errors.shadowed, 50u) << "the default light casts the box's shadow";
    EXPECT_EQ(errors.leaks + errors.acne, 0u);
    defaults.expect_common_properties();
}

TEST_F(LightPlacement, NoCameraUsesTheDefaultCamera) {
    HardCase defaults("no_camera", load_scene("scenes/hard/no_camera.gltf"));
    EXPECT_TRUE(has_warning(defaults.scene(), "no camera"));
    ASSERT_TRUE(defaults.scene().camera.is_default);
    const ShadowErrors errors = defaults.shadow_errors();
    defaults.report("default camera: " + errors.describe(edge_band_texels) + " (limits 0 and 0)");
    EXPECT_EQ(errors.leaks + errors.acne, 0u);
    defaults.expect_common_properties();
}

}  // namespace
}  // namespace xilight::hard
