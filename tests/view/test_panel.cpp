// The viewer's panel laid out headless (Dear ImGui without a window): it
// scales with the window, stays a small part of it, and offers only the
// knobs the current technique reads.
#include "view/panel_contents.hpp"
#include "view/technique_knobs.hpp"

#include <imgui.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace xilight::view {
namespace {

class HeadlessImGui {
public:
    explicit HeadlessImGui(glm::vec2 display) {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = {display.x, display.y};
        io.DeltaTime = 1.0f / 60.0f;
        unsigned char* pixels = nullptr;
        int width = 0, height = 0;
        io.Fonts->GetTexDataAsAlpha8(&pixels, &width, &height);  // builds the font atlas
    }
    ~HeadlessImGui() { ImGui::DestroyContext(); }

    // The panel's bounds once its automatic size has settled (a few frames).
    glm::vec4 lay_out(PanelContents& panel, const PanelView& view) {
        for (int frame = 0; frame < 4; ++frame) {
            ImGui::NewFrame();
            panel.draw(view);
            ImGui::Render();
        }
        return panel.bounds();
    }
};

PanelView cornell_box_view(render::Technique technique) {
    PanelView view;
    view.settings.technique = technique;
    view.settings.size = {640, 480};
    view.radius = 27.8f;
    view.ambient = glm::vec3(0.8f, 0.7f, 0.6f);
    view.max_shadow_map = 16384;
    view.fps = 12.5;
    for (const char* pass : {"shadow_back_faces_culled", "shadow_front_faces_culled", "combine", "forward", "present",
                             "panel"}) {
        view.timings.push_back({pass, 1.234});
    }
    view.light_position = {278.0f, 548.7f, 279.6f};
    view.swapchain = "B8G8R8A8_SRGB (the swapchain encodes sRGB)";
    view.shaders = "/home/someone/xilight/shaders (hot reload)";
    return view;
}

float area_fraction(glm::vec4 bounds, glm::vec2 display) { return bounds.z * bounds.w / (display.x * display.y); }

TEST(Panel, ScalesWithTheWindow) {
    EXPECT_FLOAT_EQ(panel_scale({1000, 750}), 1.0f);
    EXPECT_LT(panel_scale({640, 480}), panel_scale({1000, 750}));
    EXPECT_GT(panel_scale({1920, 1080}), panel_scale({1000, 750}));
    EXPECT_GE(panel_scale({100, 100}), 0.6f);
    EXPECT_LE(panel_scale({8000, 8000}), 2.0f);
}

// At 640x480 the panel used to cover 55% of the window and cut values off.
TEST(Panel, At640x480ItCoversLittleOfTheWindowAndFitsInIt) {
    const glm::vec2 display(640, 480);
    HeadlessImGui imgui(display);
    PanelContents panel;
    const glm::vec4 bounds = imgui.lay_out(panel, cornell_box_view(render::Technique::seed));
    EXPECT_LT(area_fraction(bounds, display), 0.25f) << bounds.z << "x" << bounds.w;
    EXPECT_LE(bounds.z, panel_max_width * display.x + 1.0f);
    EXPECT_LE(bounds.x + bounds.z, display.x);
    EXPECT_LE(bounds.y + bounds.w, display.y);
}

TEST(Panel, ALargerWindowGetsALargerPanel) {
    const PanelView view = cornell_box_view(render::Technique::seed);
    PanelContents small_panel, large_panel;
    glm::vec4 small, large;
    {
        HeadlessImGui imgui({640, 480});
        small = imgui.lay_out(small_panel, view);
    }
    {
        HeadlessImGui imgui({1920, 1080});
        large = imgui.lay_out(large_panel, view);
    }
    EXPECT_GT(large.w, small.w * 1.5f);
}

TEST(Panel, EachTechniqueListsOnlyTheKnobsItReads) {
    const auto has = [](auto t, Knob k) {
        const auto& knobs = knobs_of(t);
        return std::find(knobs.begin(), knobs.end(), k) != knobs.end();
    };
    EXPECT_FALSE(has(render::Technique::phong, Knob::samples));
    EXPECT_FALSE(has(render::Technique::phong, Knob::radius));
    EXPECT_FALSE(has(render::Technique::phong, Knob::shadow_map));
    EXPECT_FALSE(has(render::Technique::hard, Knob::samples));
    EXPECT_TRUE(has(render::Technique::hard, Knob::shadow_map));
    for (const Knob k : {Knob::samples, Knob::radius, Knob::shadow_map}) EXPECT_TRUE(has(render::Technique::seed, k));
    // The ambient term is the constant indirect light's knob; the probes have their own.
    EXPECT_TRUE(has(render::Indirect::constant, Knob::ambient));
    EXPECT_FALSE(has(render::Indirect::probes, Knob::ambient));
    for (const Knob k : {Knob::probes, Knob::probe_rays, Knob::tolerance, Knob::sky}) {
        EXPECT_TRUE(has(render::Indirect::probes, k));
        EXPECT_FALSE(has(render::Indirect::none, k));
    }
    // Every technique has its row, so the panel offers each one.
    for (const render::TechniqueName& t : render::technique_names()) {
        EXPECT_TRUE(std::any_of(technique_knobs().begin(), technique_knobs().end(),
                                [&](const TechniqueKnobs& row) { return row.technique == t.technique; }))
            << t.name;
    }
    for (const render::IndirectName& i : render::indirect_names()) {
        EXPECT_TRUE(std::any_of(indirect_knobs().begin(), indirect_knobs().end(),
                                [&](const IndirectKnobs& row) { return row.indirect == i.indirect; }))
            << i.name;
    }
}

// The panel draws the knobs of the table and no others: phong's is shorter
// than seed's by the rows of N, r and the shadow map.
TEST(Panel, UnderPhongTheSamplingKnobsAreNotShown) {
    const glm::vec2 display(1000, 750);
    glm::vec4 phong, seed;
    {
        HeadlessImGui imgui(display);
        PanelContents panel;
        phong = imgui.lay_out(panel, cornell_box_view(render::Technique::phong));
    }
    {
        HeadlessImGui imgui(display);
        PanelContents panel;
        seed = imgui.lay_out(panel, cornell_box_view(render::Technique::seed));
    }
    constexpr float row = 13.0f;  // the height of ImGui's default font at scale 1
    EXPECT_GT(seed.w - phong.w, 3.0f * row) << phong.w << " vs " << seed.w;
}

}  // namespace
}  // namespace xilight::view
