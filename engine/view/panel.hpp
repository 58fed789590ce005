// The on-screen panel (Dear ImGui) in the viewer's GLFW window: ImGui's
// context and GLFW back end around PanelContents (panel_contents.hpp).
#pragma once

#include "view/panel_contents.hpp"

struct GLFWwindow;

namespace xilight::view {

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
    bool visible_ = true;
    PanelContents contents_;
};

}  // namespace xilight::view
