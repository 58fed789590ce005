#include "render/frame/debug_views.hpp"

#include "render/frame/ao_view.hpp"
#include "render/frame/probe_view.hpp"

#include <algorithm>

namespace xilight::render {

std::span<const DebugView> debug_views() {
    static const DebugView table[] = {
        {"ao", "in place of the lit image, how open each visible surface is (grey, 1 open), from the camera's depth "
               "over a hemisphere of --radius",
         false, [](const DebugViewInputs& in) -> std::unique_ptr<FrameFeature> {
             return std::make_unique<AoView>(in.settings, in.samplers, in.resolves);
         }},
        {"probes", "the probes over the image, each a small sphere lit by its own irradiance (dark red: off)", true,
         [](const DebugViewInputs& in) -> std::unique_ptr<FrameFeature> {
             return std::make_unique<ProbeView>(in.settings.size, in.samplers, in.resolves);
         }},
    };
    return table;
}

const DebugView* find_debug_view(std::string_view name) {
    const std::span<const DebugView> views = debug_views();
    const auto found = std::find_if(views.begin(), views.end(), [&](const DebugView& v) { return v.name == name; });
    return found == views.end() ? nullptr : &*found;
}

std::optional<std::string> show_problem(const std::vector<std::string>& show) {
    for (const std::string& name : show) {
        if (find_debug_view(name)) continue;
        std::string known;
        for (const DebugView& view : debug_views()) known += std::string(known.empty() ? "" : ", ") + view.name;
        return "no debug view is called '" + name + "' (there are: " + known + ")";
    }
    return std::nullopt;
}

std::vector<const DebugView*> views_drawn(const std::vector<std::string>& show, bool probes) {
    std::vector<const DebugView*> drawn;
    for (const DebugView& view : debug_views()) {
        const bool chosen = std::find(show.begin(), show.end(), view.name) != show.end();
        if (chosen && (probes || !view.needs_probes)) drawn.push_back(&view);
    }
    return drawn;
}

std::string show_text(const std::vector<std::string>& show) {
    std::string text;
    for (const DebugView& view : debug_views()) {
        if (std::find(show.begin(), show.end(), view.name) == show.end()) continue;
        text += std::string(text.empty() ? "" : ",") + view.name;
    }
    return text;
}

}  // namespace xilight::render
