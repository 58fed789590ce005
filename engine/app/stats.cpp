#include "app/stats.hpp"

#include "app/report_text.hpp"
#include "render/camera_pose.hpp"
#include "render/options.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <optional>
#include <string>

namespace xilight::app {

namespace {

nlohmann::ordered_json vec(glm::vec3 v) { return {v.x, v.y, v.z}; }
nlohmann::ordered_json vec(glm::dvec3 v) { return {v.x, v.y, v.z}; }

}  // namespace

std::string stats_json(const RenderOptions& o, const gpu::Context& context, const render::Renderer& renderer,
                       const render::FrameResult& frame) {
    const render::RenderSettings& s = renderer.settings();
    nlohmann::ordered_json j;
    j["scene"] = o.scene.string();
    j["output"] = o.output.string();
    nlohmann::ordered_json settings = {{"technique", render::technique_name(s.technique)},
                                       {"indirect", render::indirect_name(s.indirect)},
                                       {"width", s.size.x},
                                       {"height", s.size.y}};
    // Every numeric setting, by its option's name; null where the renderer derived it.
    for (const render::RenderOption& option : render::render_options()) {
        std::string key(option.name);
        std::replace(key.begin(), key.end(), '-', '_');
        const std::optional<double> value = option.get(s);
        if (!value) {
            settings[key] = nullptr;
        } else if (option.values == render::OptionValues::number) {
            settings[key] = *value;
        } else {
            settings[key] = std::uint64_t(*value);
        }
    }
    settings["radius"] = renderer.radius();  // as derived from the scene when unset
    // The first light's: one map, or a cube of 5 or 6 faces (docs/method.md),
    // each this many texels across ("lights" has every light's).
    settings["shadow_layers"] = renderer.light_views().front().layers();
    settings["shadow_layer_size"] = renderer.light_views().front().map_size;
    settings["ambient"] = {renderer.ambient().x, renderer.ambient().y, renderer.ambient().z};
    settings["sky"] = {s.sky.x, s.sky.y, s.sky.z};
    j["settings"] = settings;
    // The camera and lights as rendered, defaults included, so that another
    // renderer can be given the same view (scripts/model_flip.py); points in
    // the file's world space.
    const scene::Camera camera = render::camera_for(renderer.scene(), s.camera);
    j["camera"] = {{"position", vec(renderer.scene().to_world(camera.position))}, {"forward", vec(camera.forward)}, {"up", vec(camera.up)},
                   {"yfov", camera.yfov}, {"ymag", camera.orthographic() ? nlohmann::ordered_json(camera.ymag) : nlohmann::ordered_json(nullptr)},
                   {"default", camera.is_default}};
    const scene::Scene& scene = renderer.scene();
    j["pose"] = scene.pose ? nlohmann::ordered_json{{"animation", scene.contents.animations[std::size_t(scene.pose->animation)].name},
                                                    {"index", scene.pose->animation},
                                                    {"seconds", scene.pose->seconds}}
                           : nlohmann::ordered_json(nullptr);
    nlohmann::ordered_json lights = nlohmann::ordered_json::array();
    for (std::size_t l = 0; l < renderer.light_views().size(); ++l) {
        const render::LightView& view = renderer.light_views()[l];
        const scene::Light& light = renderer.scene().lights[l];
        lights.push_back({{"name", light.name},
                          {"type", light_type_name(light.type)},
                          {"position", vec(renderer.scene().to_world(light.position))},
                          {"direction", vec(light.direction)},
                          {"color", vec(light.color)},
                          {"inner_cone", light.inner_cone},
                          {"outer_cone", light.outer_cone},
                          {"radius", light.radius},
                          {"default", light.is_default},
                          {"eyes", view.eyes.size()},
                          {"shadow_layers", view.layers()},
                          {"shadow_layer_size", view.map_size}});
    }
    j["lights"] = lights;
    j["device"] = {{"name", context.device_name()}, {"driver", context.driver_info()}};
    // What PNG and JPEG show (float formats store the radiance as it is).
    j["display"] = {{"exposure", o.display.exposure},
                    {"tonemap", image::tone_curve_name(o.display.curve)},
                    {"clipped_fraction", image::clipped_fraction(frame.rgba, o.display)}};
    j["executions"] = frame.frame_ms.size();
    nlohmann::ordered_json passes = nlohmann::ordered_json::object();
    double total = 0.0;
    for (const auto& p : frame.pass_ms) {
        passes[p.pass] = p.milliseconds;
        total += p.milliseconds;
    }
    j["pass_ms"] = passes;
    std::vector<double> frames = frame.frame_ms;
    std::sort(frames.begin(), frames.end());
    nlohmann::ordered_json features = nlohmann::ordered_json::object();  // each feature's share, in the frame's order
    for (const render::FeatureTiming& f : frame.feature_ms) features[f.feature] = f.milliseconds;
    j["feature_ms"] = features;
    j["frame_ms_median"] = frames.empty() ? 0.0 : frames[frames.size() / 2];
    j["frame_ms"] = frame.frame_ms;
    j["transient_bytes"] = renderer.frame_graph().device_memory_bytes();
    if (frame.gi) {
        const render::GiReport& gi = *frame.gi;
        j["gi"] = {{"probes", gi.probes},
                   {"probe_counts", {gi.counts.x, gi.counts.y, gi.counts.z}},
                   {"probe_spacing", {gi.spacing.x, gi.spacing.y, gi.spacing.z}},
                   {"active_probes", gi.active},
                   {"relocated_probes", gi.relocated},
                   {"rays_per_probe", gi.rays},
                   {"updates", gi.updates},
                   {"max_updates", gi.max_updates},
                   {"converged", gi.converged},
                   {"last_change", gi.last_change},
                   {"tolerance", s.probes.tolerance},
                   {"capture_ms", gi.capture_ms},
                   {"gpu_ms", frame.probe_ms}};
    }
    j["notes"] = renderer.notes();
    return j.dump(2) + "\n";
}

}  // namespace xilight::app
