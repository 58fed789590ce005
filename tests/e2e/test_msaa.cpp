// Multisample anti-aliasing (RenderSettings::msaa) on the device, with the
// validation layers and synchronization validation: an edge pixel of a 4x
// frame is a blend of the surfaces either side, averaged in linear radiance,
// where the 1x frame has one surface or the other; each debug view draws into
// the multisampled images and the last resolves them; counts the device lacks fail.
#include "cornell_box_device.hpp"
#include "render/frame/debug_views.hpp"
#include "render/options.hpp"
#include "render/renderer.hpp"
#include "scene/camera.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace xilight::render {
namespace {

constexpr glm::uvec2 image_size{200, 200};

class Msaa : public CornellBoxDevice {
protected:
    void TearDown() override {
        if (context_) {
            EXPECT_EQ(context_->validation_messages(), 0u) << "the validation layers reported messages";
        }
    }

    // phong and the constant ambient: each surface's colour, without shadows
    // or indirect light that would bleed one wall's colour onto the other.
    static RenderSettings flat(std::uint32_t msaa) {
        RenderSettings s;
        s.technique = Technique::phong;
        s.indirect = Indirect::constant;
        s.size = image_size;
        s.msaa = msaa;
        return s;
    }
    static FrameResult render(const RenderSettings& s) {
        Renderer renderer(*context_, *scene_, s);
        return renderer.render();
    }
    static glm::vec3 pixel(const FrameResult& f, std::uint32_t x, std::uint32_t y) {
        const std::size_t i = (std::size_t(y) * f.size.x + x) * 4;
        return {f.rgba[i], f.rgba[i + 1], f.rgba[i + 2]};
    }

};

// Green over red: near the corner the red wall's is about 0.04, the back
// wall's (white, under the warm light) about 0.37.
float chroma(glm::vec3 c) { return c.g / c.r; }
bool red(glm::vec3 c) { return chroma(c) < 0.1f; }
bool white(glm::vec3 c) { return chroma(c) > 0.3f; }

TEST_F(Msaa, AnEdgePixelIsALinearBlendOfTheSurfacesEitherSide) {
    // The vertical edge where the red wall (x = 555, on the left) meets the
    // back wall (z = 559.2), halfway up.
    const glm::vec2 corner = scene::project_to_pixel(scene_->camera, image_size, {555.0f, 274.0f, 559.2f});
    const auto row = static_cast<std::uint32_t>(corner.y);
    const auto first = static_cast<std::uint32_t>(corner.x) - 4, last = first + 8;
    const FrameResult one = render(flat(1)), four = render(flat(4));
    for (std::uint32_t x = first; x <= last; ++x) {
        const glm::vec3 c = pixel(one, x, row);
        EXPECT_TRUE(red(c) || white(c)) << "1x: pixel " << x << " is one wall or the other, not " << chroma(c);
    }
    ASSERT_TRUE(red(pixel(four, first, row)) && white(pixel(four, last, row))) << "red on the left, white on the right";
    int blends = 0;
    for (std::uint32_t x = first + 1; x < last; ++x) {
        const glm::vec3 p = pixel(four, x, row);
        if (red(p) || white(p)) continue;
        ++blends;
        // Either side's colour, from the nearest pixel wholly on that side.
        std::uint32_t left = x, right = x;
        while (!red(pixel(four, left, row))) --left;
        while (!white(pixel(four, right, row))) ++right;
        const glm::vec3 a = pixel(four, left, row), b = pixel(four, right, row);
        // The share of red the green channel says; the other channels must
        // agree if the resolve averaged linear radiance (an average of
        // encoded values would bend each channel differently).
        const float w = (p.g - b.g) / (a.g - b.g);
        EXPECT_GT(w, 0.0f);
        EXPECT_LT(w, 1.0f);
        // The share is that of the 4 samples that red covers.
        EXPECT_NEAR(4.0f * w, std::round(4.0f * w), 0.3f) << "pixel " << x << ": red share " << w;
        const glm::vec3 mix = w * a + (1.0f - w) * b;
        for (int ch : {0, 2}) {
            EXPECT_NEAR(p[ch], mix[ch], 0.02f * std::max(a[ch], b[ch]))
                << "pixel " << x << " channel " << ch << ": red share " << w;
        }
        for (int ch = 0; ch < 3; ++ch) {
            EXPECT_GE(p[ch], std::min(a[ch], b[ch]) * 0.98f) << "pixel " << x << " lies between its neighbours";
            EXPECT_LE(p[ch], std::max(a[ch], b[ch]) * 1.02f) << "pixel " << x << " lies between its neighbours";
        }
    }
    EXPECT_GE(blends, 1) << "4x: the edge crosses some pixel";
}

// Away from edges the resolve changes little: the shading runs once per
// pixel and primitive, at the pixel's centre, as in the 1x frame.
TEST_F(Msaa, InsideASurfaceTheFramesAgree) {
    const FrameResult one = render(flat(1)), four = render(flat(4));
    const glm::vec2 wall = scene::project_to_pixel(scene_->camera, image_size, {555.0f, 274.0f, 300.0f});
    const glm::vec3 a = pixel(one, std::uint32_t(wall.x), std::uint32_t(wall.y));
    const glm::vec3 b = pixel(four, std::uint32_t(wall.x), std::uint32_t(wall.y));
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(a[ch], b[ch], 1e-4f * std::max(a[ch], 1e-3f)) << ch;
}

// Every debug view (frame/debug_views.hpp), alone and all together, draws
// into the multisampled radiance and depth, and the last resolves them: every
// count the device supports renders under validation, and each view changes
// the image it draws into.
TEST_F(Msaa, EveryDebugViewRendersAtEverySupportedCountUnderValidation) {
    std::vector<std::vector<std::string>> choices;
    std::vector<std::string> all;
    for (const DebugView& view : debug_views()) {
        choices.push_back({view.name});
        all.push_back(view.name);
    }
    if (all.size() > 1) choices.push_back(all);
    for (std::uint32_t n : {1u, 2u, 4u, 8u}) {
        if (!(context_->framebuffer_sample_counts() & n)) continue;
        RenderSettings s;
        s.size = {64, 64};
        s.shadow_map = 256;
        s.probes.max_updates = 2;
        s.msaa = n;
        const FrameResult plain = render(s);
        for (const std::vector<std::string>& show : choices) {
            SCOPED_TRACE(show_text(show) + " at " + std::to_string(n) + "x");
            s.show = show;
            Renderer renderer(*context_, *scene_, s);
            const FrameResult f = renderer.render();
            std::size_t bad = 0, changed = 0;
            for (std::size_t i = 0; i < f.rgba.size(); ++i) {
                bad += !std::isfinite(f.rgba[i]) || f.rgba[i] < 0.0f;
                changed += f.rgba[i] != plain.rgba[i];
            }
            EXPECT_EQ(bad, 0u);
            EXPECT_GT(changed, f.rgba.size() / 100) << "the view draws nothing into the image";
            const auto& resources = renderer.frame_graph().graph().resources();
            const bool multisampled = std::any_of(resources.begin(), resources.end(),
                                                  [](const auto& r) { return r.name() == "radiance_msaa"; });
            EXPECT_EQ(multisampled, n > 1) << "a multisampled radiance only when multisampling";
            EXPECT_EQ(context_->validation_messages(), 0u);
        }
    }
}

TEST_F(Msaa, ACountTheDeviceLacksIsAnErrorThatSaysWhatItCan) {
    std::optional<std::uint32_t> lacked;
    for (std::uint32_t n : {2u, 8u})
        if (!(context_->framebuffer_sample_counts() & n) && !lacked) lacked = n;
    if (!lacked) GTEST_SKIP() << context_->device_name() << " supports every count";
    RenderSettings s = flat(*lacked);
    try {
        Renderer renderer(*context_, *scene_, s);
        ADD_FAILURE() << "--msaa " << *lacked << " was accepted";
    } catch (const SettingError& e) {
        const std::string message = e.what();
        EXPECT_EQ(e.setting(), "msaa");
        EXPECT_NE(message.find("cannot render " + std::to_string(*lacked) + " samples"), std::string::npos) << message;
        EXPECT_NE(message.find("it can render 1, "), std::string::npos) << message;
    }
    s.msaa = 3;
    EXPECT_THROW(Renderer(*context_, *scene_, s), SettingError);
}

}  // namespace
}  // namespace xilight::render
