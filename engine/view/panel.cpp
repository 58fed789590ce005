#include "view/panel.hpp"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

namespace xilight::view {

Panel::Panel(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the user's folder
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForVulkan(window, true);  // chains to the window's own callbacks
}

Panel::~Panel() {
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

bool Panel::wants_mouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool Panel::wants_keyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

PanelRequest Panel::build(const PanelView& view) {
    PanelRequest request;
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (visible_) request = contents_.draw(view);
    ImGui::Render();
    return request;
}

}  // namespace xilight::view
