#include "app/render_report.hpp"

#include "app/console.hpp"
#include "app/report_text.hpp"
#include "render/camera_pose.hpp"
#include "view/render_command_line.hpp"

#include <cstdio>

namespace xilight::app {
namespace {

// What shadow maps a light got, for -v.
std::string shadow_maps_words(const render::LightView& view, render::Technique technique) {
    if (!view.has_maps()) return technique == render::Technique::phong ? "no shadow map" : "no shadow map (it shadows nothing)";
    std::string words;
    if (view.eyes.size() > 1 && view.cube())
        words = format("shadow maps: a cube of %u faces %u across from each of %zu light points", view.faces,
                       view.map_size, view.eyes.size());
    else if (view.eyes.size() > 1) words = format("shadow maps: %u across from each of %zu light points", view.map_size, view.eyes.size());
    else if (view.cube()) words = format("shadow maps: a cube of %u faces %u across", view.layers(), view.map_size);
    else if (view.cascaded()) words = format("shadow maps: %u cascades and the whole scene, %u across", view.layers() - 1, view.map_size);
    else words = format("shadow map %u", view.map_size);
    // A texel's size says how fine the shadows can be; a cascade's differs per slice.
    if (!view.cascaded()) {
        words += view.orthographic ? format(", texels %.3g across", double(view.texel_size))
                                   : format(", texels %.3g across at unit distance", double(view.texel_size));
    }
    if (view.shadowing_unchecked) words += " (not checked for shadowing nothing: too many triangles)";
    return words;
}

}  // namespace

std::string rendering_summary(const render::Renderer& renderer, unsigned repeat) {
    const render::RenderSettings& s = renderer.settings();
    std::string text = std::to_string(s.size.x) + "x" + std::to_string(s.size.y) + ", " +
                       std::string(render::technique_name(s.technique));
    if (s.technique == render::Technique::seed) text += ", N = " + std::to_string(s.samples);
    if (s.technique == render::Technique::soft) text += ", " + std::to_string(s.light_samples) + " light samples";
    if (s.technique == render::Technique::pcf) text += ", " + std::to_string(s.pcf_size) + "x" + std::to_string(s.pcf_size);
    text += ", " + std::string(render::indirect_name(s.indirect));
    if (repeat > 1) text += ", x" + std::to_string(repeat);
    return text;
}

void report_render(const render::Renderer& renderer, const render::FrameResult& frame) {
    if (verbosity() != Verbosity::verbose) return;
    const render::RenderSettings& s = renderer.settings();
    std::string indirect;
    if (s.indirect == render::Indirect::constant) indirect = ", ambient " + triple(renderer.ambient());
    if (s.sky != glm::vec3(0.0f)) indirect += ", sky " + triple(s.sky);
    std::string maps;
    const std::vector<render::LightView>& views = renderer.light_views();
    for (std::size_t l = 0; l < views.size(); ++l) {
        const render::LightView& view = views[l];
        if (!maps.empty()) maps += "; ";
        if (views.size() > 1) maps += format("light %zu: ", l);
        maps += shadow_maps_words(view, s.technique);
    }
    // r is seed's hemisphere radius; no other technique has one.
    const std::string radius = s.technique == render::Technique::seed ? format("r = %g, ", double(renderer.radius())) : "";
    detail("settings: " + rendering_summary(renderer, unsigned(frame.frame_ms.size())) + ", " + radius + maps + indirect +
           format(", %u sample%s per pixel", s.msaa, s.msaa == 1 ? "" : "s"));
    if (frame.gi) {
        const render::GiReport& gi = *frame.gi;
        detail(format("probes: %ux%ux%u (%u on, %u moved off geometry), %u rays each, %u updates%s, capture %.0f ms",
                      gi.counts.x, gi.counts.y, gi.counts.z, gi.active, gi.relocated, gi.rays, gi.updates,
                      gi.converged ? " (converged)" : " (the limit)", gi.capture_ms));
    }
    const scene::Scene& scene = renderer.scene();
    const scene::Camera camera = render::camera_for(scene, s.camera);
    const char* whose = s.camera ? "" : camera.is_default ? "the default (the file has none), " : "the scene's, ";
    detail(std::string("camera: ") + whose + world_point(camera.position, scene.origin) +
           " looking along " + triple(camera.forward) + ", up " + triple(camera.up) +
           (camera.orthographic() ? format(", orthographic, %g units tall", 2.0 * double(camera.ymag))
                                  : format(", fov %g", double(glm::degrees(camera.yfov)))));
    double total = 0.0;
    for (const auto& p : frame.pass_ms) {
        detail(format("GPU %-26s %9.3f ms", p.pass.c_str(), p.milliseconds));
        total += p.milliseconds;
    }
    for (const render::FeatureTiming& f : frame.feature_ms) {
        detail(format("GPU feature %-18s %9.3f ms", f.feature.c_str(), f.milliseconds));
    }
    detail(format("GPU %-26s %9.3f ms", "total", total));
}

}  // namespace xilight::app
