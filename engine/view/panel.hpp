// The on-screen panel (Dear ImGui): frame time, per-pass GPU milliseconds,
// the settings, with widgets to change them, and the shaders' state.
#pragma once

#include "render/settings.hpp"
#include "xilight/graph/executable.hpp"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace xilight::view {

// What the panel shows.
struct PanelView {
    render::RenderSettings settings;  // as the renderer completed them
    float radius = 0.0f;              // resolved r
    glm::vec3 ambient{0.0f};          // resolved ambient irradiance
    std::uint32_t max_shadow_map = 0;
    double fps = 0.0;
    std::vector<graph::PassTiming> timings;  // the last frame's GPU milliseconds per pass
    glm::vec3 light_position{0.0f};
    std::string swapchain;      // its format and who encodes sRGB
    std::string shaders;        // where the running shaders came from
    std::string shader_errors;  // the last failed reload's messages; empty when it succeeded
};

// What the user asked for in it this frame.
struct PanelRequest {
    std::optional<render::RenderSettings> settings;
    bool screenshot = false;
};

class Panel {
public:
    explicit Panel(GLFWwindow* window);  // ImGui's context and GLFW back end
    ~Panel();
    Panel(const Panel&) = delete;
    Panel& operator=(const Panel&) = delete;

    bool wants_mouse() const;     // the cursor is over the panel
    bool wants_keyboard() const;  // a text field has the focus
    void toggle() { visible_ = !visible_; }

    // Lays out this frame's panel (ImGui::NewFrame to ImGui::Render); the
    // panel pass draws the result.
    PanelRequest build(const PanelView& view);

private:
    void settings_widgets(const PanelView& view, PanelRequest& request);

    bool visible_ = true;
    // Values being dragged: applied when the widget is let go, since every
    // change rebuilds the renderer.
    int samples_ = 0;
    float radius_ = 0.0f;
    glm::vec3 ambient_{0.0f};
    bool editing_samples_ = false, editing_radius_ = false, editing_ambient_ = false;
};

}  // namespace xilight::view
