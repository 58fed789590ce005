// The ambient-occlusion view (--show ao, render/frame/ao_view.*) on the
// device, validation on: the Cornell box's open walls are white, the back
// wall beside its crease with the ceiling is darker, and a larger radius
// darkens more of the image.
#include "cornell_box_device.hpp"
#include "render/renderer.hpp"
#include "scene/camera.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <optional>
#include <vector>

namespace xilight::render {
namespace {

constexpr glm::uvec2 image_size{200, 200};

class AoView : public CornellBoxDevice {
protected:
    void TearDown() override {
        if (context_) EXPECT_EQ(context_->validation_messages(), 0u) << "the validation layers reported messages";
    }
    static FrameResult render(std::optional<float> radius = std::nullopt) {
        RenderSettings s;
        s.technique = Technique::hard;
        s.indirect = Indirect::constant;
        s.size = image_size;
        s.msaa = 1;
        s.radius = radius;
        s.show = {"ao"};
        Renderer renderer(*context_, *scene_, s);
        return renderer.render();
    }
    // The view's value where the camera sees the scene point `p`.
    static float at(const FrameResult& f, glm::vec3 p) {
        const glm::vec2 pixel = scene::project_to_pixel(scene_->camera, image_size, p);
        const std::size_t i = (std::size_t(pixel.y) * f.size.x + std::size_t(pixel.x)) * 4;
        return f.rgba[i];
    }
    static float mean(const FrameResult& f) {
        double sum = 0;
        for (std::size_t i = 0; i < f.rgba.size(); i += 4) sum += f.rgba[i];
        return float(sum / double(f.rgba.size() / 4));
    }
};

TEST_F(AoView, OpenWallsAreWhiteAndTheBackWallDarkensBesideTheCeiling) {
    const FrameResult f = render();
    for (std::size_t i = 0; i < f.rgba.size(); i += 4) {
        ASSERT_TRUE(f.rgba[i] >= 0.0f && f.rgba[i] <= 1.0f) << "pixel " << i / 4 << ": " << f.rgba[i];
        ASSERT_EQ(f.rgba[i], f.rgba[i + 1]);
        ASSERT_EQ(f.rgba[i], f.rgba[i + 2]);
    }
    // The radius is 5% of the box's largest extent, about 28 units. The back
    // wall (z = 559.2) seen above the tall block, far from every edge, and
    // 3 units below the ceiling (y = 548.8), where part of each pixel's
    // hemisphere is inside it.
    std::vector<float> open, crease;
    for (float x = 150.0f; x <= 400.0f; x += 25.0f) {
        open.push_back(at(f, {x, 450.0f, 559.2f}));
        crease.push_back(at(f, {x, 545.8f, 559.2f}));
    }
    const auto average = [](const std::vector<float>& v) { return std::accumulate(v.begin(), v.end(), 0.0f) / float(v.size()); };
    EXPECT_GT(average(open), 0.98f);
    EXPECT_LT(average(crease), 0.85f);
}

TEST_F(AoView, ALargerRadiusDarkensMore) {
    const float r = 0.05f * 559.2f;  // the default: 5% of the box's depth
    EXPECT_LT(mean(render(2.0f * r)), mean(render(r)) - 0.005f);
}

}  // namespace
}  // namespace xilight::render
