#include "render/renderer.hpp"

#include "lighting/ambient.hpp"
#include "lighting/hemisphere.hpp"
#include "lighting/light_samples.hpp"
#include "render/cascades.hpp"
#include "render/camera_pose.hpp"
#include "render/frame_uniforms.hpp"
#include "render/gi_status.hpp"
#include "render/light_views.hpp"
#include "render/frame/debug_views.hpp"
#include "render/options.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace xilight::render {
namespace {

using gpu::check;

RenderSettings checked(RenderSettings s, const gpu::Context& context, std::vector<std::string>& notes) {
    // Every numeric setting against its row of the option table.
    for (const RenderOption& option : render_options()) {
        const std::optional<double> value = option.get(s);
        if (!value) continue;
        if (const auto problem = option.problem(*value)) {
            throw SettingError(option.name, *problem + ", got " + option.spelled(*value));
        }
    }
    if (const auto problem = show_problem(s.show)) throw SettingError("show", *problem);
    // NaN fails both comparisons.
    if (s.ambient && !(glm::all(glm::greaterThanEqual(*s.ambient, glm::vec3(0.0f))) &&
                       glm::all(glm::lessThan(*s.ambient, glm::vec3(std::numeric_limits<float>::infinity()))))) {
        throw SettingError("ambient", "expected finite values >= 0");
    }
    const std::uint32_t max_dim = context.max_image_dimension();
    if (s.size.x < 1 || s.size.y < 1 || s.size.x > max_dim || s.size.y > max_dim) {
        throw SettingError("size", "expected from 1x1 to " + std::to_string(max_dim) + "x" + std::to_string(max_dim) +
                                       " on " + context.device_name());
    }
    if (!(glm::all(glm::greaterThanEqual(s.sky, glm::vec3(0.0f))) &&
          glm::all(glm::lessThan(s.sky, glm::vec3(std::numeric_limits<float>::infinity()))))) {
        throw SettingError("sky", "expected finite values >= 0");
    }
    // A count the device lacks is an error, not a fallback: the same command
    // line renders the same image, or none.
    if (!(context.framebuffer_sample_counts() & s.msaa)) {
        std::string counts;
        for (std::uint32_t n : {1u, 2u, 4u, 8u})
            if (context.framebuffer_sample_counts() & n) counts += (counts.empty() ? "" : ", ") + std::to_string(n);
        throw SettingError("msaa", context.device_name() + " cannot render " + std::to_string(s.msaa) +
                                       " samples per pixel to colour and depth; it can render " + counts);
    }
    if (s.shadow_map > max_dim) {
        notes.push_back("shadow map " + std::to_string(s.shadow_map) + " exceeds the device limit; using " +
                        std::to_string(max_dim));
        s.shadow_map = max_dim;
    }
    return s;
}

// The scene with lights[0] moved to `position`. An area light's emitter
// primitive moves with it; a directional light keeps shining from there
// towards the scene's centre. The bounds stay the file's, so the defaults that
// follow from the scene's size do not change as the light moves.
scene::Scene with_light_at(const scene::Scene& scene, glm::vec3 position) {
    scene::Scene moved = scene;
    scene::Light& light = moved.lights.front();
    const glm::vec3 shift = position - light.position;
    light.position = position;
    for (glm::vec3& corner : light.triangles) corner += shift;
    if (light.type == scene::LightType::directional && position != scene.bounds.center()) {
        light.direction = glm::normalize(scene.bounds.center() - position);
    }
    if (light.type == scene::LightType::area && light.emitter) {
        for (scene::Vertex& v : moved.primitives.at(*light.emitter).vertices) v.position += shift;
    }
    return moved;
}

// The scene as the settings change it (a moved first light, a radius for the
// point and spot lights); none where they change nothing.
std::optional<scene::Scene> adjusted(const scene::Scene& scene, const RenderSettings& settings) {
    if (!settings.light_position && !settings.light_radius) return std::nullopt;
    scene::Scene result = settings.light_position ? with_light_at(scene, *settings.light_position) : scene;
    if (settings.light_radius) {
        for (scene::Light& light : result.lights)
            if (light.type == scene::LightType::point || light.type == scene::LightType::spot) light.radius = *settings.light_radius;
    }
    return result;
}

// The primitives whose emission is the frame's direct light: the emitters of
// its first `lights` lights that are area lights.
std::vector<bool> direct_light_primitives(const scene::Scene& scene, std::size_t lights) {
    std::vector<bool> result(scene.primitives.size(), false);
    for (std::size_t l = 0; l < lights; ++l) {
        const scene::Light& light = scene.lights[l];
        if (light.type == scene::LightType::area && light.emitter) result.at(*light.emitter) = true;
    }
    return result;
}

float default_radius(const scene::Scene& scene) {
    const glm::vec3 e = scene.bounds.extent();
    return 0.05f * std::max({e.x, e.y, e.z});
}

}  // namespace

Renderer::Renderer(const gpu::Context& context, const scene::Scene& scene, RenderSettings settings,
                   FrameOutput output, const ShaderCode& shaders, Renderer* replaced)
    : context_(context),
      settings_(checked(settings, context, notes_)),
      adjusted_scene_(adjusted(scene, settings_)),
      scene_(adjusted_scene_ ? *adjusted_scene_ : scene),
      output_(std::move(output)),
      radius_(settings_.radius.value_or(default_radius(scene_))),
      ambient_(settings_.indirect == Indirect::constant
                   ? settings_.ambient.value_or(lighting::default_ambient_irradiance(scene_))
                   : glm::vec3(0.0f)),
      light_views_(fit_light_views(scene_, settings_, notes_)),
      buffers_(context, scene_),
      materials_(context, scene_),
      samplers_(context),
      drawing_(buffers_.draws, &materials_) {
    drawing_.set_eye(camera_for(scene_, settings_.camera).position);
    if (scene_.lights.size() > light_views_.size()) {
        std::string left_out;
        for (std::size_t l = light_views_.size(); l < scene_.lights.size(); ++l)
            left_out += (left_out.empty() ? "'" : ", '") + scene_.lights[l].name + "'";
        notes_.push_back("the scene has " + std::to_string(scene_.lights.size()) + " lights; the first " +
                         std::to_string(max_lights) + " are rendered, not " + left_out);
    }
    if (settings_.ambient && settings_.indirect != Indirect::constant) {
        // In the settings' own names (the option table's), as SettingError's are.
        notes_.push_back("ambient is the constant indirect light's irradiance; with indirect light '" +
                         std::string(indirect_name(settings_.indirect)) + "' it is not used");
    }
    if (settings_.technique == Technique::seed && has_shadow_maps()) {
        std::vector<glm::vec4> directions;
        for (const glm::vec3& d : lighting::hemisphere_points(settings_.samples)) directions.emplace_back(d, 0.0f);
        hemisphere_.emplace(context, directions.size() * sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                            "hemisphere samples");
        hemisphere_->upload(std::span<const glm::vec4>(directions));
    }
    if (settings_.indirect == Indirect::probes) {
        probes_ = std::make_unique<ProbeVolume>(context, scene_, settings_.probes,
                                                direct_light_primitives(scene_, light_views_.size()),
                                                camera_for(scene_, settings_.camera).position);
        if (settings_.probes.progressive) {
            const gi::AtlasLayout& atlas = probes_->irradiance_layout();
            // The atlas's layout follows from the probe count alone (gi::AtlasLayout).
            const bool same_grid = replaced && replaced->probe_state_ &&
                                   replaced->probes_->grid().counts == probes_->grid().counts;
            if (same_grid) {
                probe_state_ = std::move(replaced->probe_state_);
                probe_state_->restart(context);
            } else {
                probe_state_ = std::make_unique<ProbeState>(context, VkExtent2D{atlas.width(), atlas.height()},
                                                            probe_irradiance_format, sizeof(GiStatus));
            }
        }
        gi_report_.emplace(context, sizeof(GiStatus), VK_BUFFER_USAGE_TRANSFER_DST_BIT, "probe status report");
        std::memset(gi_report_->mapped(), 0, sizeof(GiStatus));
    }
    compile_frame(shaders, replaced);
}

Renderer::~Renderer() = default;

void Renderer::write_uniforms() {
    const FrameUniforms uniforms = make_frame_uniforms(scene_, light_views_, settings_, ambient_, radius_);
    std::memcpy(graph_->host_memory(uniforms_), &uniforms, sizeof uniforms);
    for (const std::unique_ptr<FrameFeature>& feature : features_.list) feature->write_host(*graph_);
}

FrameInputs Renderer::frame_inputs() const {
    FrameInputs in{.settings = settings_,
                   .lights = light_views_,
                   .vertices = {.desc = {"vertices", buffers_.vertices.size()}, .buffer = buffers_.vertices.handle()},
                   .indices = {.desc = {"indices", buffers_.indices.size()}, .buffer = buffers_.indices.handle()},
                   .samplers = samplers_.handles(),
                   .drawing = drawing_,
                   .consume = output_.consume};
    if (hemisphere_) in.hemisphere = graph::ImportedBuffer{.desc = {"hemisphere", hemisphere_->size()}, .buffer = hemisphere_->handle()};
    if (readback_) {
        in.readback = graph::ImportedBuffer{.desc = {"readback", readback_->size()},
                                            .buffer = readback_->handle(),
                                            .final = graph::state_after(graph::Usage::host_read)};
    }
    if (probes_) {
        const gi::AtlasLayout& atlas = probes_->irradiance_layout();
        ProbeGiInputs& p = in.probes.emplace(ProbeGiInputs{
            .probes = probes_->grid().probe_count(),
            .rays = probes_->rays(),
            .max_updates = probes_->max_updates(),
            .atlas = {atlas.width(), atlas.height()},
            .buffers = probes_->imports(),
            .uniforms = make_probe_uniforms(*probes_, settings_),
            .report = {.desc = {"gi_report", gi_report_->size()},
                       .buffer = gi_report_->handle(),
                       .final = graph::state_after(graph::Usage::host_read)}});
        if (probe_state_) {
            p.irradiance = probe_state_->irradiance();
            p.status = probe_state_->status();
        }
    }
    return in;
}

void Renderer::compile_frame(const ShaderCode& shaders, Renderer* replaced, bool keep_pipelines) {
    graph_.reset();  // its resources are freed before the new graph allocates its own
    if (!output_.consume) {
        readback_.emplace(context_, VkDeviceSize{settings_.size.x} * settings_.size.y * 4 * sizeof(float),
                          VK_BUFFER_USAGE_TRANSFER_DST_BIT, "readback");
    }
    FrameFeatures previous = std::move(features_);
    DeclaredFrame frame = declare_frame(frame_inputs());
    std::vector<std::unique_ptr<FrameFeature>>& features = frame.features.list;
    // The pipelines' layouts come from the passes' declared uses, which a new size does not change.
    const std::string key = pipeline_key(frame.graph, settings_, buffers_, shaders);
    std::vector<std::unique_ptr<FrameFeature>>* source = nullptr;
    if (keep_pipelines && !previous.list.empty()) {
        source = &previous.list;
    } else if (replaced && !replaced->features_.list.empty() && replaced->pipeline_key_ == key) {
        source = &replaced->features_.list;
        pipeline_key_ = key;
    }
    if (source && source->size() != features.size()) {
        throw std::logic_error("compile_frame: the frame whose pipelines are taken has other features");
    }
    if (source) {
        for (std::size_t i = 0; i < features.size(); ++i) features[i]->take_pipelines(*(*source)[i]);
    } else {
        const PipelineInputs in{context_, frame.graph, settings_, buffers_, materials_.layout(), shaders};
        for (const std::unique_ptr<FrameFeature>& feature : features) feature->create_pipelines(in);
        pipeline_key_ = key;
    }
    features_ = std::move(frame.features);
    uniforms_ = frame.uniforms;
    graph_ = std::make_unique<graph::ExecutableGraph>(context_.graph_device(), std::move(frame.graph),
                                                      graph::ExecutableOptions{.frames_in_flight = output_.frames_in_flight});
    write_uniforms();  // for a frame recorded once and submitted as often as wanted
}

void Renderer::record(VkCommandBuffer cmd) {
    graph_->record(cmd);
    write_uniforms();  // into the copy the frame just recorded reads
}

bool Renderer::has_shadow_maps() const { return render::has_shadow_maps(light_views_); }

void Renderer::set_camera(const std::optional<CameraPose>& camera) {
    if (settings_.camera == camera) return;  // the viewer sets it every frame; the cascades fit a new one only
    settings_.camera = camera;
    drawing_.set_eye(camera_for(scene_, settings_.camera).position);
    fit_cascades_to_camera();
}

void Renderer::fit_cascades_to_camera() {
    for (LightView& view : light_views_)
        if (view.cascaded()) fit_cascades(view, scene_, camera_for(scene_, settings_.camera), settings_.aspect());
}

void Renderer::resize(glm::uvec2 size) {
    RenderSettings resized = settings_;
    resized.size = size;
    std::vector<std::string> ignored;
    settings_ = checked(resized, context_, ignored);
    fit_cascades_to_camera();
    compile_frame(ShaderCode::built_in(), nullptr, true);  // the pipelines are kept: a size does not change them
}

void Renderer::set_show(const std::vector<std::string>& show) {
    if (const auto problem = show_problem(show)) throw SettingError("show", *problem);
    if (show_text(settings_.show) == show_text(show)) return;
    settings_.show = show;
    compile_frame(ShaderCode::built_in());  // a view's pipelines come and go with its passes
}

std::optional<GiReport> Renderer::gi_report() const {
    if (!probes_) return std::nullopt;
    GiStatus status;
    std::memcpy(&status, gi_report_->mapped(), sizeof status);
    const gi::ProbeGrid& grid = probes_->grid();
    float change = 0.0f;
    std::memcpy(&change, &status.max_change, sizeof change);
    return GiReport{.probes = grid.probe_count(),
                    .active = probes_->active(),
                    .relocated = probes_->relocated(),
                    .rays = probes_->rays(),
                    .counts = grid.counts,
                    .spacing = grid.spacing,
                    .updates = status.updates,
                    .max_updates = settings_.probes.progressive ? 0u : probes_->max_updates(),
                    .converged = status.converged != 0,
                    .last_change = change,
                    .capture_ms = probes_->capture_ms()};
}

FrameResult Renderer::render(std::uint32_t executions) {
    if (!readback_) throw std::logic_error("Renderer::render() needs the readback output");
    std::vector<graph::PassTiming> passes;  // the names and handles; the times are per_pass's medians
    std::vector<std::vector<double>> per_pass;
    FrameResult result;
    context_.submit_and_wait([&](VkCommandBuffer cmd) { record(cmd); }, std::max(executions, std::uint32_t{1}), [&] {
        passes = graph_->timings();
        per_pass.resize(passes.size());
        double total = 0.0;
        for (std::size_t i = 0; i < passes.size(); ++i) {
            per_pass[i].push_back(passes[i].milliseconds);
            total += passes[i].milliseconds;
        }
        if (!passes.empty()) result.frame_ms.push_back(total);
    });
    for (const std::unique_ptr<FrameFeature>& feature : features_.list) result.feature_ms.push_back({feature->name()});
    for (std::size_t i = 0; i < passes.size(); ++i) {
        std::vector<double>& ms = per_pass[i];
        std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
        passes[i].milliseconds = ms[ms.size() / 2];
        const std::size_t feature = features_.feature_of(passes[i].handle.index);
        result.feature_ms[feature].milliseconds += passes[i].milliseconds;
        if (features_.list[feature].get() == features_.probes) result.probe_ms += passes[i].milliseconds;
    }
    result.pass_ms = std::move(passes);
    result.size = settings_.size;
    result.rgba.resize(std::size_t{settings_.size.x} * settings_.size.y * 4);
    std::memcpy(result.rgba.data(), readback_->mapped(), result.rgba.size() * sizeof(float));
    result.gi = gi_report();
    return result;
}

}  // namespace xilight::render
