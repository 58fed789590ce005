// Lights placed where frustum fitting is hard: inside a closed box, touching
// a surface, in the plane of a receiver; and scenes without a light or a
// camera, where the loader's defaults apply.
#include "hard_case.hpp"

#include <cmath>

namespace xilight::hard {
namespace {

void expect_everything_in_shadow(HardCase& scene_case) {
    const ShadowErrors errors = scene_case.shadow_errors();
    scene_case.report("every receiver: " + errors.describe(edge_band_texels) + " (limits 0 and 0)");
    EXPECT_EQ(errors.lit, 0u) << "the scene has no lit point";
    EXPECT_GT(errors.shadowed, 2000u) << "the camera sees surfaces facing the light";
    EXPECT_EQ(errors.leaks, 0u);
}

using LightPlacement = HardCaseTest;

// The spot's cone (75 degrees) reaches the box's walls up to its own plane:
// a cube of five faces holds it (OneMapWhere... below).
TEST_F(LightPlacement, SpotLightInsideAClosedBox) {
    HardCase box("light_in_box", load_scene("scenes/hard/light_in_box.gltf"));
    expect_everything_in_shadow(box);
    box.expect_common_properties();
}

// A point light shines everywhere: inside a closed box it gets a cube of six
// faces, and every receiver outside the box is in shadow.
TEST_F(LightPlacement, PointLightInsideAClosedBoxShadowsEverything) {
    scene::Scene scene = load_scene("scenes/hard/light_in_box.gltf");
    scene.lights.front().type = scene::LightType::point;
    HardCase box("light_in_box as a point light", std::move(scene));
    EXPECT_EQ(box.light_view().layers(), 6u);
    expect_everything_in_shadow(box);
    box.expect_common_properties();
}

// A lamp in the middle of a closed room: a cube of six maps, and every wall,
// the floor and the ceiling gets the shadow of the cube between it and the
// light, where ray casting from the light puts it (seen from two corners).
TEST_F(LightPlacement, PointLightInAClosedRoomShadowsEveryWall) {
    const char* names[] = {"+x wall", "-x wall", "ceiling", "+z wall", "-z wall", "floor"};
    std::size_t shadowed[6] = {};
    for (const float corner : {1.0f, -1.0f}) {
        scene::Scene scene = load_scene("scenes/hard/point_in_room.gltf");
        scene.camera.position = glm::vec3(3.5f, 3.5f, 3.5f) * glm::vec3(corner, 1.0f, corner);
        scene.camera.forward =
            glm::normalize(glm::vec3(-2.0f * corner, 1.5f, -2.0f * corner) - scene.camera.position);
        const glm::vec3 right = glm::normalize(glm::cross(scene.camera.forward, glm::vec3(0.0f, 1.0f, 0.0f)));
        scene.camera.up = glm::cross(right, scene.camera.forward);
        HardCase room(corner > 0 ? "point_in_room from +x+z" : "point_in_room from -x-z", std::move(scene));
        EXPECT_EQ(room.light_view().layers(), 6u);
        for (std::size_t surface = 0; surface < 6; ++surface) {
            const ShadowErrors errors = room.shadow_errors(edge_band_texels, on_primitive(surface));
            if (errors.lit + errors.shadowed == 0) continue;  // not in this view
            room.report(std::string(names[surface]) + ": " + errors.describe(edge_band_texels) + " (limits 0 and 0)");
            EXPECT_EQ(errors.acne, 0u) << names[surface];
            EXPECT_EQ(errors.leaks, 0u) << names[surface];
            shadowed[surface] += errors.shadowed;
        }
        room.expect_common_properties();
    }
    for (std::size_t surface = 0; surface < 6; ++surface) {
        EXPECT_GT(shadowed[surface], 50u) << names[surface] << " has a shadow";
    }
}

// One map when the light casts no shadow outside it (the Cornell box: its
// walls reach up to the light's plane, with nothing behind them); a cube
// when it does: a point light with geometry all around it (six faces), a spot
// inside a box, whose walls reach its plane with the ground behind them, and
// an area light beside a wall that reaches its plane, with a room behind it
// (five faces: nothing behind them is lit). A cube's faces are 90 degrees
// and half the map's size.
TEST_F(LightPlacement, OneMapWhereItHoldsEverythingTheLightReachesACubeWhereNot) {
    const auto view_of = [](const char* path, std::optional<scene::LightType> type) {
        scene::Scene scene = load_scene(path);
        if (type) scene.lights.front().type = *type;
        return render::fit_light_view(scene, scene.lights.front(), 1024);
    };
    const render::LightView cornell = view_of("scenes/cornell_box.gltf", std::nullopt);
    EXPECT_EQ(cornell.layers(), 1u);
    EXPECT_EQ(cornell.map_size, 1024u);
    EXPECT_EQ(view_of("scenes/hard/light_in_box.gltf", std::nullopt).layers(), 5u);
    const render::LightView point = view_of("scenes/hard/light_in_box.gltf", scene::LightType::point);
    EXPECT_EQ(point.layers(), 6u);
    EXPECT_EQ(point.map_size, 512u);
    EXPECT_FLOAT_EQ(point.proj[0][0], 1.0f) << "90 degrees across";
    const render::LightView rooms = view_of("scenes/gi/two_rooms.gltf", std::nullopt);
    EXPECT_EQ(rooms.layers(), 5u);
    // Every point in front of the area light lies in one face; behind it, in none.
    const glm::vec3 light = load_scene("scenes/gi/two_rooms.gltf").lights.front().position;
    EXPECT_EQ(render::shadow_layer(rooms, light + glm::vec3(0.0f, -1.0f, 0.0f)), 0u);   // below: front
    EXPECT_TRUE(render::shadow_layer(rooms, light + glm::vec3(4.0f, -0.2f, -1.0f)).has_value());  // far beside it
    EXPECT_FALSE(render::shadow_layer(rooms, light + glm::vec3(0.0f, 1.0f, 0.0f)).has_value());  // above: back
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
    // The default sun shines from behind the camera: the box's shadow falls mostly behind it.
    EXPECT_GT(errors.shadowed, 20u) << "the default light casts the box's shadow";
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
