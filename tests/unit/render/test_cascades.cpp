// A directional light's cascades (render/cascades.hpp), on the CPU: when a
// light gets them, which layer tests a point, and how they follow the camera.
#include "render/cascades.hpp"

#include "flat_quad.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace xilight::render {
namespace {

using test_scenes::flat_quad;

// A ground `size` across at y = 0 and a unit box on it, under a sun.
scene::Scene ground_and_box(float size) {
    scene::Scene s;
    s.materials = {scene::Material{}};
    const float h = 0.5f * size;
    s.primitives.push_back(flat_quad({-h, 0, h}, {h, 0, h}, {h, 0, -h}, {-h, 0, -h}));
    s.primitives.push_back(flat_quad({-0.5f, 1, 0.5f}, {0.5f, 1, 0.5f}, {0.5f, 1, -0.5f}, {-0.5f, 1, -0.5f}));
    s.primitives.push_back(flat_quad({-0.5f, 0, 0.5f}, {0.5f, 0, 0.5f}, {0.5f, 1, 0.5f}, {-0.5f, 1, 0.5f}));
    s.bounds = {{-h, 0, -h}, {h, 1, h}};
    scene::Light sun;
    sun.type = scene::LightType::directional;
    sun.direction = glm::normalize(glm::vec3(1.0f, -1.0f, 0.3f));
    s.lights = {sun};
    return s;
}

scene::Camera camera_at(glm::vec3 eye, glm::vec3 target) {
    scene::Camera c;
    c.position = eye;
    c.forward = glm::normalize(target - eye);
    c.up = glm::normalize(glm::cross(glm::cross(c.forward, glm::vec3(0, 1, 0)), c.forward));
    c.yfov = glm::radians(40.0f);
    c.znear = 0.01f;
    c.zfar = 1000.0f;
    return c;
}

LightView cascaded_view(const scene::Scene& s, const scene::Camera& camera) {
    return cascaded(fit_light_view(s, s.lights.front(), 2048), s, camera, 1.0f);
}

const scene::Scene large = ground_and_box(200.0f);
const scene::Camera close_up = camera_at({2.0f, 1.5f, 2.5f}, {0.0f, 0.3f, 0.0f});

TEST(Cascades, ACloseUpOfALargeGroundGetsCascades) {
    const LightView lv = cascaded_view(large, close_up);
    ASSERT_TRUE(lv.cascaded());
    EXPECT_FALSE(lv.cube());
    EXPECT_EQ(lv.layers(), view_cascades + 1);
    EXPECT_EQ(lv.map_size, 1024u);
    EXPECT_GE(layer_zoom(lv, 0), 4.0f);
    EXPECT_GT(layer_zoom(lv, 0), layer_zoom(lv, view_cascades - 1)) << "the nearest slice has the finest texels";
    EXPECT_FLOAT_EQ(layer_zoom(lv, view_cascades), 1.0f) << "the last layer is the whole scene's";
    const glm::vec3 box(0.0f, 0.5f, 0.0f);
    EXPECT_EQ(shadow_layer(lv, box), 0u);
    EXPECT_FLOAT_EQ(world_texel_size(lv, box), lv.texel_size / layer_zoom(lv, 0));
    // Far off the view, only the whole scene's layer holds a point.
    EXPECT_EQ(shadow_layer(lv, glm::vec3(90.0f, 0.0f, -90.0f)), view_cascades);
}

TEST(Cascades, ASceneSeenWholeKeepsItsOneMap) {
    const scene::Scene small = ground_and_box(4.0f);
    const LightView lv = cascaded_view(small, camera_at({6.0f, 5.0f, 7.0f}, {0.0f, 0.0f, 0.0f}));
    EXPECT_FALSE(lv.cascaded());
    EXPECT_EQ(lv.layers(), 1u);
    EXPECT_EQ(lv.map_size, 2048u);
}

// Every point of the ground the camera sees, at each pixel of a 64 x 64
// image, is tested in a cascade, never in the coarse whole-scene layer.
TEST(Cascades, EverySurfaceTheCameraSeesLiesInACascade) {
    const LightView lv = cascaded_view(large, close_up);
    const glm::vec3 right = glm::normalize(glm::cross(close_up.forward, close_up.up));
    const float tan_half = std::tan(0.5f * close_up.yfov);
    std::size_t seen = 0;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            const glm::vec2 ndc((x + 0.5f) / 32.0f - 1.0f, 1.0f - (y + 0.5f) / 32.0f);
            const glm::vec3 ray = close_up.forward + tan_half * (ndc.x * right + ndc.y * close_up.up);
            if (ray.y >= 0.0f) continue;  // the sky
            const glm::vec3 on_ground = close_up.position + ray * (-close_up.position.y / ray.y);
            if (std::abs(on_ground.x) > 100.0f || std::abs(on_ground.z) > 100.0f) continue;
            ++seen;
            const std::optional<std::uint32_t> layer = shadow_layer(lv, on_ground);
            ASSERT_TRUE(layer.has_value());
            EXPECT_LT(*layer, view_cascades) << "ground point " << on_ground.x << ", " << on_ground.z;
        }
    }
    EXPECT_GT(seen, 1000u);
}

TEST(Cascades, TheCascadesFollowTheCamera) {
    LightView lv = cascaded_view(large, close_up);
    const glm::vec3 box(0.0f, 0.5f, 0.0f), elsewhere(40.0f, 0.0f, 40.0f);
    EXPECT_EQ(shadow_layer(lv, box), 0u);
    fit_cascades(lv, large, camera_at(elsewhere + glm::vec3(2.0f, 1.5f, 2.5f), elsewhere), 1.0f);
    EXPECT_EQ(lv.layers(), view_cascades + 1);
    EXPECT_EQ(shadow_layer(lv, elsewhere), 0u);
    EXPECT_EQ(shadow_layer(lv, box), view_cascades) << "the box is out of view now";
}

// Each cascade's centre lies on its own texel grid, so that a camera moving
// slides the square by whole texels.
TEST(Cascades, EachSquareIsSnappedToItsTexels) {
    const LightView lv = cascaded_view(large, close_up);
    const glm::mat4 whole_to_world = glm::inverse(lv.views.back());
    for (std::uint32_t c = 0; c < view_cascades; ++c) {
        const float zoom = layer_zoom(lv, c);
        // The cascade's view is zoom * (whole's view - centre): its offset from the whole's gives the centre.
        const glm::vec2 centre = -glm::vec2((lv.views[c] * whole_to_world)[3]) / zoom;
        const float texel = lv.texel_size / zoom;
        for (int axis = 0; axis < 2; ++axis) {
            const float in_texels = centre[axis] / texel;
            EXPECT_NEAR(in_texels, std::round(in_texels), 1e-2f) << "cascade " << c << " axis " << axis;
        }
    }
}

}  // namespace
}  // namespace xilight::render
