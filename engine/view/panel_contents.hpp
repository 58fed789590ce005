// What the panel shows and offers, laid out with Dear ImGui between
// ImGui::NewFrame and ImGui::Render, without a window system (panel.hpp
// connects it to GLFW), so that its layout can be tested headless. It scales
// with the window and offers only the current technique's knobs
// (technique_knobs.hpp).
#pragma once

#include "render/renderer.hpp"
#include "render/settings.hpp"
#include "view/technique_knobs.hpp"
#include "xilight/graph/executable.hpp"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace xilight::view {

// What the panel shows.
struct PanelView {
    render::RenderSettings settings;  // as the renderer completed them
    float radius = 0.0f;              // resolved r
    glm::vec3 ambient{0.0f};          // resolved ambient irradiance
    std::uint32_t max_shadow_map = 0;
    double fps = 0.0;
    std::vector<graph::PassTiming> timings;  // the last frame's GPU milliseconds per pass
    glm::vec3 light_position{0.0f};   // render space, like the settings' camera
    glm::dvec3 origin{0.0};           // render space's in the file's world space, which the panel shows
    std::string swapchain;      // its format and who encodes sRGB
    std::string shaders;        // where the running shaders came from
    std::string shader_errors;  // the last failed reload's messages; empty when it succeeded
    std::optional<render::GiReport> gi;  // with probes: what their updates have done
    std::string animation;      // the animation's name, time and whether it plays; empty: none
};

// What the user asked for in it this frame.
struct PanelRequest {
    std::optional<render::RenderSettings> settings;
    bool screenshot = false;
};

// The text scale of the panel in a window of `size` pixels: 1 at 1000x750,
// smaller in smaller windows (0.6 at the least), larger in larger ones (2 at most).
float panel_scale(glm::vec2 size);

// The widest part of the window the panel may take.
inline constexpr float panel_max_width = 0.45f;

class PanelContents {
public:
    PanelRequest draw(const PanelView& view);
    // Where the panel lay in the last frame, in window pixels: top-left and size.
    glm::vec4 bounds() const { return bounds_; }

private:
    void settings_widgets(const PanelView& view, PanelRequest& request);
    bool knob_widget(Knob knob, const PanelView& view, render::RenderSettings& settings);
    bool debug_view_boxes(render::RenderSettings& settings);

    glm::vec4 bounds_{0.0f};
    // Values being dragged: applied when the widget is let go, since every
    // change rebuilds the renderer.
    int samples_ = 0;
    float radius_ = 0.0f;
    glm::vec3 ambient_{0.0f};
    int probes_ = 0;
    float tolerance_ = 0.0f;
    glm::vec3 sky_{0.0f};
    bool editing_samples_ = false, editing_radius_ = false, editing_ambient_ = false, editing_probes_ = false,
         editing_tolerance_ = false, editing_sky_ = false;
};

}  // namespace xilight::view
