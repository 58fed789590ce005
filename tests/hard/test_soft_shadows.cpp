// The soft technique's shadows follow the light's size: under a square area
// light, a plate covering half of the floor's sky casts a straight penumbra
// whose exact profile is the share of the emitter that each floor point sees
// past the plate's edge (scenes/hard/penumbra_small.gltf, penumbra_large.gltf).
#include "hard_case.hpp"

#include "lighting/area_light.hpp"
#include "lighting/light_samples.hpp"

#include <algorithm>
#include <cmath>

namespace xilight::hard {
namespace {

using SoftShadows = HardCaseTest;

constexpr float light_height = 4.0f;  // the generator's (scripts/make_hard_scenes.py, penumbra)
constexpr float plate_height = 2.0f;  // the plate covers x < 0 at this height

// The part of a polygon with x > x0 (one Sutherland-Hodgman step).
std::vector<glm::vec3> clip_to_x_above(const std::vector<glm::vec3>& polygon, float x0) {
    std::vector<glm::vec3> kept;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::vec3 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
        if (a.x > x0) kept.push_back(a);
        if ((a.x > x0) != (b.x > x0)) kept.push_back(a + (b - a) * ((x0 - a.x) / (b.x - a.x)));
    }
    return kept;
}

// The share of the light's irradiance at floor point p that passes the
// plate's edge: a ray from p to emitter point e clears the plate where it
// crosses the plate's height at x > 0, that is where e.x > -p.x (H - h) / h.
float exact_visible_share(const scene::Light& light, glm::vec3 p) {
    const float x0 = -p.x * (light_height - plate_height) / plate_height;
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    float visible = 0.0f, whole = 0.0f;
    for (std::size_t t = 0; t + 2 < light.triangles.size(); t += 3) {
        const std::vector<glm::vec3> triangle(light.triangles.begin() + t, light.triangles.begin() + t + 3);
        whole += lighting::polygon_form_factor(triangle, p, up);
        const std::vector<glm::vec3> part = clip_to_x_above(triangle, x0);
        if (part.size() >= 3) visible += lighting::polygon_form_factor(part, p, up);
    }
    return whole > 0.0f ? visible / whole : 1.0f;
}

struct ProfileError {
    float mean = 0.0f, worst = 0.0f;
    std::size_t pixels = 0;
};

// How far frame / phong (the rendered share of the light) is from the exact
// share of `light`'s emitter, over the floor's pixels in the penumbra and a
// band around it.
ProfileError profile_error(HardCase& penumbra, const render::FrameResult& frame, const scene::Light& light) {
    const std::vector<PixelTruth>& pixels = penumbra.truth();
    ProfileError error;
    double sum = 0.0;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        if (pixels[i].kind == PixelKind::background || pixels[i].kind == PixelKind::silhouette) continue;
        if (pixels[i].primitive != 0) continue;  // the floor
        const float exact = exact_visible_share(light, pixels[i].position);
        const float unshadowed = rgb(penumbra.phong(), i).r;
        if (unshadowed <= 0.0f || exact <= 0.02f || exact >= 0.98f) continue;
        const float rendered = rgb(frame, i).r / unshadowed;
        const float e = std::abs(rendered - exact);
        sum += e;
        error.worst = std::max(error.worst, e);
        ++error.pixels;
    }
    error.mean = error.pixels ? static_cast<float>(sum / error.pixels) : 0.0f;
    return error;
}

ProfileError profile_error(HardCase& penumbra, const render::FrameResult& frame) {
    return profile_error(penumbra, frame, penumbra.scene().lights.front());
}

// soft's penumbra follows the exact profile where hard's is a step from 0 to
// 1; the larger light's penumbra is wider, as the truth's is. What is left
// of the 16 points' own staircase, after the smoothing between them, is
// printed (docs/method.md quotes it).
TEST_F(SoftShadows, PenumbraFollowsTheExactShareOfTheLightThatEachPointSees) {
    std::size_t small_width = 0;
    for (const char* name : {"penumbra_small", "penumbra_large"}) {
        HardCase penumbra(name, load_scene(std::string("scenes/hard/") + name + ".gltf"), 2048);
        const ProfileError soft = profile_error(penumbra, penumbra.soft());
        const ProfileError hard = profile_error(penumbra, penumbra.hard());
        penumbra.report("share of the light in the penumbra, against the exact one over " +
                        std::to_string(soft.pixels) + " pixels: soft mean error " + number("%.3f", soft.mean) +
                        ", worst " + number("%.3f", soft.worst) + " (limits 0.05, 0.15); hard mean " +
                        number("%.3f", hard.mean) + ", worst " + number("%.3f", hard.worst));
        EXPECT_GT(soft.pixels, 500u) << "the camera sees the penumbra";
        EXPECT_LT(soft.mean, 0.05f);
        EXPECT_LT(soft.worst, 0.15f);
        EXPECT_GT(hard.mean, 4.0f * soft.mean) << "the test tells a hard edge from a penumbra";
        if (small_width == 0) {
            small_width = soft.pixels;
        } else {
            EXPECT_GT(soft.pixels, 2 * small_width) << "a larger light casts a wider penumbra";
        }
    }
}

// A spot light with a radius (extras.radius, scenes/hard/penumbra_ball.gltf)
// casts the penumbra of a ball: soft spreads its eyes over the ball's
// outline seen along its axis, a disc across it, and its profile follows the
// share of that disc each floor point sees past the plate's edge. Without a
// radius the same light casts a hard shadow.
TEST_F(SoftShadows, ABallLightCastsThePenumbraOfItsRadius) {
    scene::Scene scene = load_scene("scenes/hard/penumbra_ball.gltf");
    ASSERT_EQ(scene.lights.front().radius, 0.5f) << "the loader reads extras.radius";
    HardCase ball("penumbra_ball", scene, 2048);
    // The exact share is that of a disc of the ball's radius at its height,
    // facing down (a 256-gon, wound counter-clockwise seen from below).
    scene::Light disc = scene.lights.front();
    disc.triangles = lighting::disc_triangles(disc.position, glm::vec3(0.0f, -1.0f, 0.0f), disc.radius, 256);
    const ProfileError soft = profile_error(ball, ball.soft(), disc);
    const ProfileError hard = profile_error(ball, ball.hard(), disc);
    ball.report("share of the ball in the penumbra, against the exact share of its disc over " +
                std::to_string(soft.pixels) + " pixels: soft mean error " + number("%.3f", soft.mean) + ", worst " +
                number("%.3f", soft.worst) + " (limits 0.05, 0.15); hard mean " + number("%.3f", hard.mean));
    EXPECT_GT(soft.pixels, 500u) << "the camera sees the penumbra";
    EXPECT_LT(soft.mean, 0.05f);
    EXPECT_LT(soft.worst, 0.15f);
    EXPECT_GT(hard.mean, 4.0f * soft.mean);
    scene.lights.front().radius = 0.0f;
    HardCase point("penumbra_ball without its radius", scene, 2048);
    const ProfileError sharp = profile_error(point, point.soft(), disc);
    point.report("without its radius, soft's mean error against the disc's share " + number("%.3f", sharp.mean));
    EXPECT_GT(sharp.mean, 4.0f * soft.mean) << "a point casts a hard shadow";
}

}  // namespace
}  // namespace xilight::hard
