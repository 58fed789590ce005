// KHR_materials_unlit: the camera sees an unlit surface's base colour as its
// radiance, in light and in shadow alike, with indirect light on; the same
// surface lit differs. The Cornell box's red wall is made unlit in memory:
// the block's shadow falls on it, and the area light and probes light it.
#include "ground_truth.hpp"
#include "hard_case.hpp"
#include "no_device.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace xilight::hard {
namespace {

constexpr glm::uvec2 image_size{96, 96};

struct WallPixels {
    std::size_t count = 0;
    float largest_difference = 0.0f;  // from the base colour, any channel
    float smallest_difference = INFINITY;
};

// The pixels that see the red wall away from its edges, against its base colour.
WallPixels red_wall(const scene::Scene& scene, const render::FrameResult& frame, std::uint32_t red) {
    const RayCaster caster(scene);
    WallPixels wall;
    const glm::vec3 base = scene.materials[red].base_color;
    for (std::uint32_t y = 1; y + 1 < image_size.y; ++y) {
        for (std::uint32_t x = 1; x + 1 < image_size.x; ++x) {
            bool on_wall = true;
            for (const glm::ivec2 d : {glm::ivec2(0, 0), glm::ivec2(-1, 0), glm::ivec2(1, 0), glm::ivec2(0, -1), glm::ivec2(0, 1)}) {
                const auto hit = caster.camera_hit(scene.camera.position,
                                                   camera_ray(scene, image_size, x + d.x + 0.5, y + d.y + 0.5));
                on_wall = on_wall && hit && scene.primitives[hit->primitive].material == red;
            }
            if (!on_wall) continue;
            const glm::vec3 difference = glm::abs(rgb(frame, std::size_t(y) * image_size.x + x) - base);
            const float largest = std::max({difference.x, difference.y, difference.z});
            wall.largest_difference = std::max(wall.largest_difference, largest);
            wall.smallest_difference = std::min(wall.smallest_difference, largest);
            ++wall.count;
        }
    }
    return wall;
}

TEST(Unlit, TheCameraSeesTheBaseColourInLightAndShadow) {
    if (!device()) XILIGHT_NO_DEVICE(no_device_reason());
    scene::Scene scene = load_scene("scenes/cornell_box.gltf");
    const auto red = std::find_if(scene.materials.begin(), scene.materials.end(),
                                  [](const scene::Material& m) { return m.name == "red"; });
    ASSERT_NE(red, scene.materials.end());
    const auto red_index = std::uint32_t(red - scene.materials.begin());
    render::RenderSettings settings;
    settings.size = image_size;
    settings.msaa = 1;  // each pixel shades its centre, where the rays above go

    const render::FrameResult lit = render_checked(scene, settings);
    const WallPixels lit_wall = red_wall(scene, lit, red_index);
    red->unlit = true;
    const render::FrameResult unlit = render_checked(scene, settings);
    const WallPixels unlit_wall = red_wall(scene, unlit, red_index);
    EXPECT_EQ(bad_values(unlit), 0u);

    std::printf("red wall: %zu pixels; unlit, at most %g from its base colour; lit, at least %g\n", unlit_wall.count,
                double(unlit_wall.largest_difference), double(lit_wall.smallest_difference));
    ASSERT_GT(unlit_wall.count, 200u);
    EXPECT_LE(unlit_wall.largest_difference, 1e-6f) << "every unlit pixel is the base colour";
    EXPECT_GT(lit_wall.smallest_difference, 0.01f) << "lit, the wall's radiance is not its reflectance";
}

}  // namespace
}  // namespace xilight::hard
