#include "app/render_report.hpp"

#include "app/console.hpp"

#include <cstdio>

namespace xilight::app {
namespace {

std::string format(const char* pattern, auto... values) {
    char text[256];
    std::snprintf(text, sizeof text, pattern, values...);
    return text;
}

std::string triple(glm::vec3 v) { return format("%g, %g, %g", double(v.x), double(v.y), double(v.z)); }

}  // namespace

std::string rendering_summary(const render::Renderer& renderer, unsigned repeat) {
    const render::RenderSettings& s = renderer.settings();
    std::string text = std::to_string(s.size.x) + "x" + std::to_string(s.size.y) + ", " +
                       std::string(render::technique_name(s.technique));
    if (s.technique == render::Technique::seed) text += ", N = " + std::to_string(s.samples);
    if (repeat > 1) text += ", x" + std::to_string(repeat);
    return text;
}

void report_render(const render::Renderer& renderer, const render::FrameResult& frame) {
    if (verbosity() != Verbosity::verbose) return;
    const render::RenderSettings& s = renderer.settings();
    detail("settings: " + rendering_summary(renderer, unsigned(frame.frame_ms.size())) +
           format(", r = %g, shadow map %u, ambient ", double(renderer.radius()), s.shadow_map) +
           triple(renderer.ambient()));
    if (s.camera) {
        detail("camera: " + triple(s.camera->position) + " -> " + triple(s.camera->target) + ", up " +
               triple(s.camera->up) + format(", fov %g", double(s.camera->yfov_degrees)));
    } else {
        detail("camera: the scene's");
    }
    double total = 0.0;
    for (const auto& p : frame.pass_ms) {
        detail(format("GPU %-26s %9.3f ms", p.pass.c_str(), p.milliseconds));
        total += p.milliseconds;
    }
    detail(format("GPU %-26s %9.3f ms", "total", total));
}

}  // namespace xilight::app
