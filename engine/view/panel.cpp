#include "view/panel.hpp"

#include "view/controls.hpp"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

#include <algorithm>
#include <cfloat>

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
    if (visible_) {
        ImGui::SetNextWindowPos({8, 8}, ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowBgAlpha(0.75f);
        ImGui::Begin("xilight view", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
        double total = 0.0;
        for (const auto& t : view.timings) total += t.milliseconds;
        ImGui::Text("%.1f fps, GPU %.2f ms, %ux%u", view.fps, total, view.settings.size.x, view.settings.size.y);
        for (const auto& t : view.timings) ImGui::Text("  %-26s %8.3f ms", t.pass.c_str(), t.milliseconds);
        ImGui::Separator();
        settings_widgets(view, request);
        ImGui::Separator();
        ImGui::Text("light  %.4g, %.4g, %.4g", view.light_position.x, view.light_position.y, view.light_position.z);
        if (view.settings.camera) {
            const glm::vec3 p = view.settings.camera->position, t = view.settings.camera->target;
            ImGui::Text("camera %.4g, %.4g, %.4g -> %.4g, %.4g, %.4g", p.x, p.y, p.z, t.x, t.y, t.z);
        } else {
            ImGui::TextUnformatted("camera the scene's");
        }
        ImGui::Text("window %s", view.swapchain.c_str());
        ImGui::Text("shaders %s", view.shaders.c_str());
        if (!view.shader_errors.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
            ImGui::PushTextWrapPos(ImGui::GetFontSize() * 50.0f);
            ImGui::TextUnformatted(view.shader_errors.c_str());
            ImGui::PopTextWrapPos();
            ImGui::PopStyleColor();
        }
        request.screenshot = ImGui::Button("Screenshot (P)");
        if (ImGui::CollapsingHeader("Keys")) {
            ImGui::TextUnformatted("left drag: orbit   wheel: zoom");
            for (const KeyBinding& b : key_bindings()) ImGui::Text("%-13.*s %.*s", int(b.name.size()), b.name.data(),
                                                                  int(b.what.size()), b.what.data());
        }
        ImGui::End();
    }
    ImGui::Render();
    return request;
}

void Panel::settings_widgets(const PanelView& view, PanelRequest& request) {
    render::RenderSettings s = view.settings;
    int technique = static_cast<int>(s.technique);
    bool changed = false;
    for (render::Technique t : {render::Technique::phong, render::Technique::hard, render::Technique::seed}) {
        if (t != render::Technique::phong) ImGui::SameLine();
        if (ImGui::RadioButton(render::technique_name(t).data(), &technique, static_cast<int>(t))) {
            s.technique = t;
            changed = true;
        }
    }
    if (!editing_samples_) samples_ = int(s.samples);
    ImGui::SliderInt("N", &samples_, 1, 4096, "%d", ImGuiSliderFlags_Logarithmic);
    editing_samples_ = ImGui::IsItemActive();
    if (ImGui::IsItemDeactivatedAfterEdit()) {
        s.samples = std::uint32_t(std::clamp(samples_, 1, 4096));
        changed = true;
    }
    if (!editing_radius_) radius_ = view.radius;
    ImGui::DragFloat("r", &radius_, std::max(view.radius, 1e-3f) * 0.01f, 0.0f, FLT_MAX, "%.4g");
    editing_radius_ = ImGui::IsItemActive();
    if (ImGui::IsItemDeactivatedAfterEdit()) {
        s.radius = std::max(radius_, 0.0f);
        changed = true;
    }
    if (ImGui::BeginCombo("shadow map", std::to_string(s.shadow_map).c_str())) {
        for (std::uint32_t size = 64; size <= view.max_shadow_map; size *= 2) {
            if (ImGui::Selectable(std::to_string(size).c_str(), size == s.shadow_map)) {
                s.shadow_map = size;
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    if (!editing_ambient_) ambient_ = view.ambient;
    ImGui::DragFloat3("ambient", &ambient_.x, 0.01f, 0.0f, FLT_MAX, "%.4g");
    editing_ambient_ = ImGui::IsItemActive();
    if (ImGui::IsItemDeactivatedAfterEdit()) {
        s.ambient = glm::max(ambient_, glm::vec3(0.0f));
        changed = true;
    }
    if (changed) request.settings = s;
}

}  // namespace xilight::view
