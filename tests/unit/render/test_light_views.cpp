// fit_light_views (render/light_views.hpp), on the CPU: which lights get
// maps, and which kept theirs without the proof that they shadow nothing.
#include "lighting/shadow_casting.hpp"
#include "render/light_views.hpp"

#include "flat_quad.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace xilight::render {
namespace {

using test_scenes::flat_quad;

// A flat ground of `columns` x `rows` unit tiles at y = 0 (two triangles
// each), with a unit box standing on it if `box`, under a sun.
scene::Scene tiled_ground(int columns, int rows, bool box) {
    scene::Scene s;
    s.materials = {scene::Material{}};
    for (int x = 0; x < columns; ++x)
        for (int z = 0; z < rows; ++z)
            s.primitives.push_back(flat_quad({float(x), 0, float(z + 1)}, {float(x + 1), 0, float(z + 1)},
                                        {float(x + 1), 0, float(z)}, {float(x), 0, float(z)}));
    if (box) s.primitives.push_back(flat_quad({0, 0, 0.5f}, {1, 0, 0.5f}, {1, 1, 0.5f}, {0, 1, 0.5f}));
    s.bounds = {{0, 0, 0}, {float(columns), 1, float(rows)}};
    scene::Light sun;
    sun.type = scene::LightType::directional;
    sun.direction = glm::normalize(glm::vec3(0.1f, -1.0f, 0.2f));
    s.lights = {sun};
    return s;
}

std::vector<LightView> views_of(const scene::Scene& s) {
    RenderSettings settings;
    settings.technique = Technique::hard;
    std::vector<std::string> notes;
    return fit_light_views(s, settings, notes);
}

TEST(LightViews, AGroundAloneGetsNoMaps) {
    const std::vector<LightView> views = views_of(tiled_ground(2, 2, false));
    ASSERT_EQ(views.size(), 1u);
    EXPECT_FALSE(views[0].has_maps());
}

TEST(LightViews, AnOccluderGivesMapsThatWereChecked) {
    const std::vector<LightView> views = views_of(tiled_ground(2, 2, true));
    ASSERT_EQ(views.size(), 1u);
    EXPECT_TRUE(views[0].has_maps());
    EXPECT_FALSE(views[0].shadowing_unchecked);
}

// 64 x 40 tiles: 5120 triangles, more pairs than the test visits. The
// ground shadows nothing, but the light keeps its maps, and says why (-v).
TEST(LightViews, TooManyTrianglesKeepTheMapsUnchecked) {
    const scene::Scene ground = tiled_ground(64, 40, false);
    ASSERT_GT(std::uint64_t(5120) * 5120, lighting::max_shadow_pair_tests);
    const std::vector<LightView> views = views_of(ground);
    ASSERT_EQ(views.size(), 1u);
    EXPECT_TRUE(views[0].has_maps());
    EXPECT_TRUE(views[0].shadowing_unchecked);
}

}  // namespace
}  // namespace xilight::render
