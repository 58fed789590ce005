// End to end on the device (lavapipe in CI): the Cornell box through the
// whole renderer, with the validation layers and synchronization validation.
#include "cornell_box_device.hpp"
#include "render/renderer.hpp"
#include "scene/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

namespace xilight::render {
namespace {

constexpr glm::uvec2 image_size{200, 200};

class CornellBox : public CornellBoxDevice {
protected:
    static void TearDownTestSuite() {
        images_.clear();
        CornellBoxDevice::TearDownTestSuite();
    }

    // Each technique is rendered once and shared by the tests.
    static const FrameResult& render(Technique technique) {
        auto it = images_.find(technique);
        if (it != images_.end()) return it->second;
        RenderSettings settings;
        settings.technique = technique;
        settings.size = image_size;
        settings.shadow_map = 1024;
        settings.radius = 30.0f;  // the thesis's radius for this scene
        settings.indirect = render::Indirect::constant;  // the thesis's ambient term
        Renderer renderer(*context_, *scene_, settings);
        return images_.emplace(technique, renderer.render()).first->second;
    }

    static glm::vec3 pixel_at(const FrameResult& f, glm::vec3 world) {
        const glm::vec2 p = scene::project_to_pixel(scene_->camera, f.size, world);
        const std::size_t i = (std::size_t(p.y) * f.size.x + std::size_t(p.x)) * 4;
        return {f.rgba[i], f.rgba[i + 1], f.rgba[i + 2]};
    }
    static float luminance(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

    static inline std::map<Technique, FrameResult> images_;
};

TEST_F(CornellBox, EveryTechniqueRendersFinitePixelsWithoutValidationMessages) {
    for (Technique t : {Technique::phong, Technique::hard, Technique::seed}) {
        const FrameResult& f = render(t);
        ASSERT_EQ(f.rgba.size(), std::size_t(image_size.x) * image_size.y * 4);
        std::size_t bad = 0;
        for (float v : f.rgba) bad += !std::isfinite(v) || v < 0.0f;
        EXPECT_EQ(bad, 0u) << technique_name(t) << ": NaN, Inf or negative values";
    }
    EXPECT_EQ(context_->validation_messages(), 0u);
}

TEST_F(CornellBox, RedWallOnTheLeftGreenOnTheRight) {
    const FrameResult& f = render(Technique::phong);
    const glm::vec3 red = pixel_at(f, {555.0f, 274.0f, 300.0f});
    const glm::vec3 green = pixel_at(f, {0.0f, 274.0f, 300.0f});
    EXPECT_LT(scene::project_to_pixel(scene_->camera, f.size, {555.0f, 274.0f, 300.0f}).x, image_size.x / 2.0f);
    EXPECT_GT(red.r, 3.0f * red.g);
    EXPECT_GT(green.g, 1.5f * green.r);
}

// (100, 0, 40) lies in the short block's shadow from the light's centre;
// (450, 0, 100) sees the whole light.
TEST_F(CornellBox, TheFloorInTheShortBlocksShadowIsDarkerThanTheLitFloor) {
    const glm::vec3 shadowed{100.0f, 0.0f, 40.0f}, lit{450.0f, 0.0f, 100.0f};
    for (Technique t : {Technique::hard, Technique::seed}) {
        const FrameResult& f = render(t);
        EXPECT_LT(luminance(pixel_at(f, shadowed)), 0.8f * luminance(pixel_at(f, lit))) << technique_name(t);
    }
    const FrameResult& phong = render(Technique::phong);
    EXPECT_GT(luminance(pixel_at(phong, shadowed)), 0.8f * luminance(pixel_at(phong, lit)))
        << "without shadows the two points are lit alike";
}

// Where hard equals phong bit for bit, the shadow test passed (or no direct
// light arrives): there seed must equal hard exactly too.
TEST_F(CornellBox, SeedAndHardAgreeExactlyWhereTheLightIsVisible) {
    const FrameResult& phong = render(Technique::phong);
    const FrameResult& hard = render(Technique::hard);
    const FrameResult& seed = render(Technique::seed);
    std::size_t lit = 0, disagree = 0, shadowed = 0;
    for (std::size_t i = 0; i < hard.rgba.size(); i += 4) {
        const bool visible = hard.rgba[i] == phong.rgba[i] && hard.rgba[i + 1] == phong.rgba[i + 1] &&
                             hard.rgba[i + 2] == phong.rgba[i + 2];
        if (!visible) {
            ++shadowed;
            continue;
        }
        ++lit;
        for (int c = 0; c < 3; ++c) disagree += seed.rgba[i + c] != hard.rgba[i + c];
    }
    EXPECT_EQ(disagree, 0u);
    EXPECT_GT(lit, hard.rgba.size() / 4 / 2) << "most of the image sees the light";
    EXPECT_GT(shadowed, 100u) << "the blocks cast shadows";
}

}  // namespace
}  // namespace xilight::render
