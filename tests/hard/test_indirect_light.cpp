// Indirect light from the probes on hard cases: finite everywhere, exact
// where the answer is known, and never through a wall.
#include "hard_case.hpp"
#include "no_device.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace xilight::hard {
namespace {

class IndirectLight : public ::testing::Test {
protected:
    void SetUp() override {
        if (!device()) XILIGHT_NO_DEVICE(no_device_reason());
    }
};

render::RenderSettings probes(glm::uvec2 size = {64, 64}) {
    render::RenderSettings s;
    s.size = size;
    s.shadow_map = 512;
    return s;
}

// An axis-aligned box of quads (counter-clockwise from the side they face),
// facing out of it or, for a room, into it; `skip` leaves faces out (bit i: face i).
void add_box(scene::Scene& s, glm::vec3 lo, glm::vec3 hi, bool room, std::uint32_t material, unsigned skip = 0) {
    const glm::vec3 c[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                            {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
    const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};
    scene::Primitive p;
    p.material = material;
    for (int f = 0; f < 6; ++f) {
        if (skip & (1u << f)) continue;
        const auto& q = quads[f];
        glm::vec3 n = glm::normalize(glm::cross(c[q[1]] - c[q[0]], c[q[2]] - c[q[0]]));
        if (room) n = -n;
        const auto base = static_cast<std::uint32_t>(p.vertices.size());
        for (int k = 0; k < 4; ++k) p.vertices.push_back({c[q[k]], n});
        const std::uint32_t out[6] = {0, 1, 2, 0, 2, 3}, in[6] = {0, 2, 1, 0, 3, 2};
        for (std::uint32_t i : (room ? in : out)) p.indices.push_back(base + i);
    }
    s.primitives.push_back(std::move(p));
    s.bounds.min = glm::min(s.bounds.min, lo);
    s.bounds.max = glm::max(s.bounds.max, hi);
}

scene::Camera camera_at(glm::vec3 position, glm::vec3 target, float yfov_degrees, float far) {
    scene::Camera c;
    c.position = position;
    c.forward = glm::normalize(target - position);
    const glm::vec3 right = glm::normalize(glm::cross(c.forward, glm::vec3(0, 1, 0)));
    c.up = glm::cross(right, c.forward);
    c.yfov = glm::radians(yfov_degrees);
    c.znear = 0.01f;
    c.zfar = far;
    return c;
}

float mean_luminance(const render::FrameResult& f) {
    double sum = 0.0;
    for (std::size_t i = 0; i < std::size_t{f.size.x} * f.size.y; ++i) {
        const glm::vec3 c = rgb(f, i);
        sum += 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    }
    return static_cast<float>(sum / (double(f.size.x) * f.size.y));
}

// Every scene of the source tree, with the default: no NaN, no infinity, no
// negative radiance, whatever the geometry does to the probes (walls thinner
// than their spacing, probes inside solids, scenes far larger than the grid).
TEST_F(IndirectLight, EveryHardAndEvaluationSceneRendersFinite) {
    std::size_t scenes = 0;
    for (const char* folder : {"scenes/hard", "scenes/gi", "scenes/leak", "scenes/seams"}) {
        for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(XILIGHT_SOURCE_DIR) / folder)) {
            if (entry.path().extension() != ".gltf") continue;
            const scene::Scene scene = scene::load_gltf(entry.path());
            render::RenderSettings s = probes();
            s.sky = glm::vec3(0.2f);  // rays that leave open scenes bring light back too
            const render::FrameResult frame = render_checked(scene, s);
            ASSERT_TRUE(frame.gi);
            std::printf("[%s] %u of %u probes on, %u updates%s, bad values %zu\n", entry.path().filename().c_str(),
                        frame.gi->active, frame.gi->probes, frame.gi->updates, frame.gi->converged ? " (converged)" : "",
                        bad_values(frame));
            EXPECT_EQ(bad_values(frame), 0u) << entry.path();
            EXPECT_GE(frame.gi->updates, 1u) << entry.path();
            ++scenes;
        }
    }
    EXPECT_GE(scenes, 20u);
}

// A ground under a uniform sky, with its one light below it: every point of
// the ground sees the whole sky, so its irradiance is pi L and its radiance
// albedo times L, what the probes' rays that leave the scene must bring back.
TEST_F(IndirectLight, AGroundUnderTheSkyReflectsItsAlbedoTimesTheSky) {
    scene::Scene s;
    s.source = "ground under the sky";
    s.materials = {{.name = "ground", .base_color = glm::vec3(0.6f, 0.5f, 0.4f)}};
    s.bounds = {glm::vec3(std::numeric_limits<float>::max()), glm::vec3(-std::numeric_limits<float>::max())};
    add_box(s, {-10.0f, -0.1f, -10.0f}, {10.0f, 0.0f, 10.0f}, false, 0);
    s.camera = camera_at({0.0f, 4.0f, 0.001f}, {0.0f, 0.0f, 0.0f}, 40.0f, 50.0f);
    s.lights.push_back({.name = "under", .type = scene::LightType::directional, .direction = {0.0f, 1.0f, 0.0f},
                        .color = glm::vec3(1.0f)});
    render::RenderSettings settings = probes();
    settings.sky = glm::vec3(0.5f, 1.0f, 2.0f);
    const render::FrameResult frame = render_checked(s, settings);
    const glm::vec3 expected = s.materials[0].base_color * settings.sky;
    float worst = 0.0f;
    for (std::size_t i = 0; i < std::size_t{frame.size.x} * frame.size.y; ++i) {
        const glm::vec3 error = glm::abs(rgb(frame, i) / expected - 1.0f);
        worst = std::max({worst, error.r, error.g, error.b});
    }
    std::printf("[ground under the sky] worst relative error of albedo x sky: %.4f (%u updates)\n", worst,
                frame.gi->updates);
    EXPECT_LT(worst, 0.02f);
}

// Two closed rooms sharing a wall, 1% of the scene's size thick down to
// 0.25% of the probe spacing (0.02% of the scene); a spot light in one. Nothing reaches the other room,
// so any light there came through the wall: the probes it cannot see must
// not light it.
class SealedRooms : public IndirectLight, public ::testing::WithParamInterface<float> {};

TEST_P(SealedRooms, NoLightThroughTheWall) {
    scene::Scene s;
    s.source = "sealed rooms";
    s.materials = {{.name = "white", .base_color = glm::vec3(0.8f)}};
    s.bounds = {glm::vec3(std::numeric_limits<float>::max()), glm::vec3(-std::numeric_limits<float>::max())};
    const float wall = GetParam();
    add_box(s, {0.0f, 0.0f, 0.0f}, {4.0f, 3.0f, 4.0f}, true, 0);            // lit room
    add_box(s, {4.0f, 0.0f, 0.0f}, {4.0f + wall, 3.0f, 4.0f}, false, 0);     // the wall between, solid
    add_box(s, {4.0f + wall, 0.0f, 0.0f}, {8.0f + wall, 3.0f, 4.0f}, true, 0);  // dark room
    s.lights.push_back({.name = "spot", .type = scene::LightType::spot, .position = {2.0f, 2.8f, 2.0f},
                        .direction = {0.0f, -1.0f, 0.0f}, .color = glm::vec3(20.0f), .inner_cone = 0.6f,
                        .outer_cone = 1.0f});
    render::RenderSettings settings = probes({96, 96});
    // Looking at the shared wall from inside each room.
    s.camera = camera_at({1.0f, 1.5f, 2.0f}, {4.0f, 1.5f, 2.0f}, 70.0f, 20.0f);
    const float lit = mean_luminance(render_checked(s, settings));
    s.camera = camera_at({7.0f + wall, 1.5f, 2.0f}, {4.0f + wall, 1.5f, 2.0f}, 70.0f, 20.0f);
    const render::FrameResult dark_frame = render_checked(s, settings);
    const float dark = mean_luminance(dark_frame);
    // Direct light alone: what the shadow maps let through a wall thinner than their texels.
    settings.indirect = render::Indirect::none;
    const float direct = mean_luminance(render_checked(s, settings));
    std::printf("[sealed rooms, wall %.3g thick, %.2g%% of the probe spacing] mean luminance: lit room %.4g, "
                "dark room %.4g (ratio %.2g; direct light alone %.2g), %u of %u probes on\n",
                wall, 100.0f * wall / dark_frame.gi->spacing.x, lit, dark, dark / lit, direct / lit,
                dark_frame.gi->active, dark_frame.gi->probes);
    EXPECT_GT(lit, 0.01f);
    // The probes add next to nothing: what they add is the bounce of that direct light.
    EXPECT_LT(dark - direct, 1e-3f * lit);
    if (wall >= 0.05f) {
        EXPECT_LT(dark, 1e-4f * lit);
    } else {
        EXPECT_LT(direct, 5e-3f * lit);  // docs/robustness.md, known limits
    }
}

// 1% of the scene (14% of the default probe spacing, 0.57 here); 7%, 1% and 0.25% of the spacing.
INSTANTIATE_TEST_SUITE_P(Walls, SealedRooms, ::testing::Values(0.08f, 0.04f, 0.0057f, 0.0014f));

}  // namespace
}  // namespace xilight::hard
