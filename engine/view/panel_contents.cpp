#include "view/panel_contents.hpp"

#include "render/frame/debug_views.hpp"

#include "render/options.hpp"

#include "view/controls.hpp"
#include "view/technique_knobs.hpp"

#include <imgui.h>

#include <algorithm>
#include <cfloat>

namespace xilight::view {

float panel_scale(glm::vec2 size) { return std::clamp(std::min(size.x / 1000.0f, size.y / 750.0f), 0.6f, 2.0f); }

PanelRequest PanelContents::draw(const PanelView& view) {
    PanelRequest request;
    const ImVec2 window = ImGui::GetIO().DisplaySize;
    const float scale = panel_scale({window.x, window.y});
    const float margin = 8.0f * scale;
    ImGui::SetNextWindowPos({margin, margin}, ImGuiCond_FirstUseEver);
    // Never wider than panel_max_width of the window nor taller than it: the
    // rest scrolls, and the scene stays in view.
    ImGui::SetNextWindowSizeConstraints({0.0f, 0.0f},
                                        {panel_max_width * window.x, std::max(window.y - 2.0f * margin, 1.0f)});
    ImGui::SetNextWindowBgAlpha(0.75f);
    ImGui::Begin("xilight view", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::SetWindowFontScale(scale);
    double total = 0.0;
    for (const auto& t : view.timings) total += t.milliseconds;
    ImGui::Text("%.1f fps, GPU %.2f ms, %ux%u", view.fps, total, view.settings.size.x, view.settings.size.y);
    if (ImGui::CollapsingHeader("Passes")) {  // the probes' updates make the list long
        for (const auto& t : view.timings) ImGui::Text("  %-24s %7.3f ms", t.pass.c_str(), t.milliseconds);
    }
    if (!view.animation.empty()) ImGui::TextWrapped("%s", view.animation.c_str());
    ImGui::Separator();
    settings_widgets(view, request);
    if (ImGui::CollapsingHeader("Light, camera, window")) {
        // In the file's coordinates, with the digits a far scene needs.
        const glm::dvec3 light = glm::dvec3(view.light_position) + view.origin;
        ImGui::Text("light  %.7g, %.7g, %.7g", light.x, light.y, light.z);
        if (view.settings.camera) {
            const glm::dvec3 p = glm::dvec3(view.settings.camera->position) + view.origin;
            const glm::dvec3 t = glm::dvec3(view.settings.camera->target) + view.origin;
            ImGui::Text("camera %.7g, %.7g, %.7g", p.x, p.y, p.z);
            ImGui::Text("target %.7g, %.7g, %.7g", t.x, t.y, t.z);
        } else {
            ImGui::TextUnformatted("camera the scene's");
        }
        ImGui::TextWrapped("window %s", view.swapchain.c_str());
        ImGui::TextWrapped("shaders %s", view.shaders.c_str());
    }
    if (!view.shader_errors.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
        ImGui::TextWrapped("%s", view.shader_errors.c_str());
        ImGui::PopStyleColor();
    }
    request.screenshot = ImGui::Button("Screenshot (P)");
    if (ImGui::CollapsingHeader("Keys")) {
        ImGui::TextUnformatted("left drag: orbit   wheel: zoom");
        for (const KeyBinding& b : key_bindings()) {
            ImGui::Text("%-13.*s %.*s", int(b.name.size()), b.name.data(), int(b.what.size()), b.what.data());
        }
    }
    const ImVec2 position = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    bounds_ = {position.x, position.y, size.x, size.y};
    ImGui::End();
    return request;
}

void PanelContents::settings_widgets(const PanelView& view, PanelRequest& request) {
    render::RenderSettings s = view.settings;
    int technique = static_cast<int>(s.technique);
    bool changed = false;
    std::size_t column = 0;
    for (const TechniqueKnobs& row : technique_knobs()) {
        if (column++ % 3 != 0) ImGui::SameLine();  // three a row: six fit a small window's panel
        if (ImGui::RadioButton(render::technique_name(row.technique).data(), &technique, static_cast<int>(row.technique))) {
            s.technique = row.technique;
            changed = true;
        }
    }
    for (const Knob knob : knobs_of(view.settings.technique)) changed = knob_widget(knob, view, s) || changed;
    int indirect = static_cast<int>(s.indirect);
    ImGui::TextUnformatted("indirect");
    for (const IndirectKnobs& row : indirect_knobs()) {
        ImGui::SameLine();
        if (ImGui::RadioButton(render::indirect_name(row.indirect).data(), &indirect, static_cast<int>(row.indirect))) {
            s.indirect = row.indirect;
            changed = true;
        }
    }
    for (const Knob knob : knobs_of(view.settings.indirect)) changed = knob_widget(knob, view, s) || changed;
    changed = debug_view_boxes(s) || changed;
    if (view.gi) {
        const render::GiReport& gi = *view.gi;
        ImGui::Text("probes %ux%ux%u, %u on, %u rays", gi.counts.x, gi.counts.y, gi.counts.z, gi.active, gi.rays);
        ImGui::Text("%u updates, %s (last change %.2g%%)", gi.updates, gi.converged ? "converged" : "converging",
                    100.0 * double(gi.last_change));
    }
    if (changed) request.settings = s;
}

// A checkbox for each debug view this frame can draw (those that need probes
// only with probes); true when one was switched.
bool PanelContents::debug_view_boxes(render::RenderSettings& s) {
    bool changed = false;
    for (const render::DebugView& view : render::debug_views()) {
        if (view.needs_probes && s.indirect != render::Indirect::probes) continue;
        const auto chosen = std::find(s.show.begin(), s.show.end(), view.name);
        bool shown = chosen != s.show.end();
        const bool clicked = ImGui::Checkbox((std::string("show ") + view.name).c_str(), &shown);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", view.help);
        if (!clicked) continue;
        if (shown) s.show.push_back(view.name);
        else s.show.erase(chosen);
        changed = true;
    }
    return changed;
}

namespace {

// A logarithmic slider over a whole-number setting's range (its option row);
// true when an edit ended, `value` then within the range.
bool whole_slider(const char* label, int& value, render::Setting setting, bool& editing) {
    const render::RenderOption& row = render::render_option(setting);
    ImGui::SliderInt(label, &value, int(row.min), int(row.max), "%d", ImGuiSliderFlags_Logarithmic);
    editing = ImGui::IsItemActive();
    if (!ImGui::IsItemDeactivatedAfterEdit()) return false;
    value = std::clamp(value, int(row.min), int(row.max));
    return true;
}

}  // namespace

// One knob's widget; true when its edit is to be applied.
bool PanelContents::knob_widget(Knob knob, const PanelView& view, render::RenderSettings& s) {
    ImGui::PushItemWidth(ImGui::GetFontSize() * 12.0f);  // sliders as wide as the text around them, not the window
    bool changed = false;
    switch (knob) {
    case Knob::samples:
        if (!editing_samples_) samples_ = int(s.samples);
        changed = whole_slider("N", samples_, render::Setting::samples, editing_samples_);
        if (changed) render::render_option(render::Setting::samples).set(s, samples_);
        break;
    case Knob::radius:
        if (!editing_radius_) radius_ = view.radius;
        ImGui::DragFloat("r", &radius_, std::max(view.radius, 1e-3f) * 0.01f, 0.0f, FLT_MAX, "%.4g");
        editing_radius_ = ImGui::IsItemActive();
        if ((changed = ImGui::IsItemDeactivatedAfterEdit())) s.radius = std::max(radius_, 0.0f);
        break;
    case Knob::shadow_map:
        if (ImGui::BeginCombo("shadow map", std::to_string(s.shadow_map).c_str())) {
            for (std::uint32_t size = 64; size <= view.max_shadow_map; size *= 2) {
                if (ImGui::Selectable(std::to_string(size).c_str(), size == s.shadow_map)) {
                    s.shadow_map = size;
                    changed = true;
                }
            }
            ImGui::EndCombo();
        }
        break;
    case Knob::ambient:
        if (!editing_ambient_) ambient_ = view.ambient;
        ImGui::DragFloat3("ambient", &ambient_.x, 0.01f, 0.0f, FLT_MAX, "%.3g");
        editing_ambient_ = ImGui::IsItemActive();
        if ((changed = ImGui::IsItemDeactivatedAfterEdit())) s.ambient = glm::max(ambient_, glm::vec3(0.0f));
        break;
    case Knob::probes:
        if (!editing_probes_) probes_ = int(view.gi ? view.gi->probes : s.probes.budget.value_or(512));
        changed = whole_slider("probes", probes_, render::Setting::probes, editing_probes_);
        if (changed) {
            render::render_option(render::Setting::probes).set(s, probes_);
            s.probes.spacing.reset();
        }
        break;
    case Knob::probe_rays:
        if (ImGui::BeginCombo("rays", std::to_string(s.probes.rays).c_str())) {
            for (std::uint32_t rays = 64; rays <= 1024; rays *= 2) {
                if (ImGui::Selectable(std::to_string(rays).c_str(), rays == s.probes.rays)) {
                    s.probes.rays = rays;
                    changed = true;
                }
            }
            ImGui::EndCombo();
        }
        break;
    case Knob::tolerance:
        if (!editing_tolerance_) tolerance_ = s.probes.tolerance;
        {
            const render::RenderOption& row = render::render_option(render::Setting::gi_tolerance);
            ImGui::DragFloat("tolerance", &tolerance_, 0.001f, float(row.min), float(row.max), "%.3g",
                             ImGuiSliderFlags_Logarithmic);
            editing_tolerance_ = ImGui::IsItemActive();
            changed = ImGui::IsItemDeactivatedAfterEdit();
            if (changed) row.set(s, std::clamp(double(tolerance_), row.min, row.max));
        }
        break;
    case Knob::sky:
        if (!editing_sky_) sky_ = s.sky;
        ImGui::DragFloat3("sky", &sky_.x, 0.01f, 0.0f, FLT_MAX, "%.3g");
        editing_sky_ = ImGui::IsItemActive();
        if ((changed = ImGui::IsItemDeactivatedAfterEdit())) s.sky = glm::max(sky_, glm::vec3(0.0f));
        break;
    }
    ImGui::PopItemWidth();
    return changed;
}

}  // namespace xilight::view
