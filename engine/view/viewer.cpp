#include "view/viewer.hpp"

#include "view/screenshot.hpp"

#include "render/camera_pose.hpp"
#include "render/frame/debug_views.hpp"
#include "text/one_line.hpp"
#include "view/render_command_line.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace xilight::view {
namespace {

std::string format_name(VkFormat format) {
    switch (format) {
    case VK_FORMAT_B8G8R8A8_SRGB: return "B8G8R8A8_SRGB";
    case VK_FORMAT_R8G8B8A8_SRGB: return "R8G8B8A8_SRGB";
    case VK_FORMAT_B8G8R8A8_UNORM: return "B8G8R8A8_UNORM";
    case VK_FORMAT_R8G8B8A8_UNORM: return "R8G8B8A8_UNORM";
    default: return "format " + std::to_string(int(format));
    }
}

std::string describe(const render::Renderer& r) {
    const render::RenderSettings& s = r.settings();
    char text[160];
    std::snprintf(text, sizeof text, "%s, N %u, r %.4g, shadow map %u, ambient %.4g,%.4g,%.4g, %ux%u",
                  render::technique_name(s.technique).data(), s.samples, r.radius(), s.shadow_map, r.ambient().x,
                  r.ambient().y, r.ambient().z, s.size.x, s.size.y);
    return text;
}

}  // namespace

Surface::Surface(const Window& window, const gpu::Context& context)
    : instance_(context.instance()), surface_(window.create_surface(context.instance())) {
    VkBool32 supported = VK_FALSE;
    vkGetPhysicalDeviceSurfaceSupportKHR(context.physical_device(), context.queue_family(), surface_, &supported);
    if (!supported) {
        vkDestroySurfaceKHR(instance_, surface_, nullptr);
        throw std::runtime_error(context.device_name() + " cannot present to the window from its graphics queue");
    }
}

Surface::~Surface() { vkDestroySurfaceKHR(instance_, surface_, nullptr); }

Viewer::Viewer(Window& window, const gpu::Context& context, scene::Scene scene, ViewerOptions options)
    : window_(window),
      context_(context),
      scene_(std::make_unique<scene::Scene>(std::move(scene))),
      options_(std::move(options)),
      surface_(window, context),
      swapchain_(context, surface_.handle(), window.framebuffer_size(), options_.prefer_srgb),
      sync_(context, options_.frames_in_flight),
      panel_(window.handle()),
      panel_renderer_(context, swapchain_.format(), swapchain_.is_srgb()),
      present_(context, swapchain_.format(), !swapchain_.is_srgb(), options_.display),
      camera_(*scene_, options_.settings.camera),
      light_(options_.settings.light_position),
      code_(render::ShaderCode::built_in()) {
    if (!options_.shaders.empty()) reloader_.emplace(options_.shaders);
    render::RenderSettings settings = options_.settings;
    settings.size = swapchain_.size();
    rebuild(settings, code_);
    if (scene_->pose) animation_seconds_ = scene_->pose->seconds;
    log("window " + format_name(swapchain_.format()) +
        (swapchain_.is_srgb() ? " (the swapchain encodes sRGB)" : " (present.frag encodes sRGB)") +
        (reloader_ ? ", watching " + options_.shaders.string() : std::string()));
}

Viewer::~Viewer() { sync_.wait_all(); }

// File names and shader compilers' messages: each line escaped
// (text/one_line.hpp), the lines of a compiler's report kept apart.
void Viewer::log(const std::string& message) const {
    std::string lines;
    for (std::size_t begin = 0; begin <= message.size();) {
        const std::size_t end = std::min(message.find('\n', begin), message.size());
        lines += (begin == 0 ? "" : "\n") + text::one_line(std::string_view(message).substr(begin, end - begin));
        begin = end + 1;
    }
    std::fprintf(stderr, "xilight view: frame %llu: %s\n", static_cast<unsigned long long>(frame_), lines.c_str());
}

void Viewer::run() {
    const auto start = std::chrono::steady_clock::now();
    if (!options_.script.empty() && options_.frames && options_.script.back().frame >= *options_.frames) {
        log("note: the script has events after the last frame (" + std::to_string(*options_.frames - 1) + ")");
    }
    if (options_.play) toggle_playing();
    while (!window_.should_close() && (!options_.frames || frame_ < *options_.frames)) {
        window_.poll();
        handle_input();
        run_script_events();
        reload_shaders();
        advance_animation();
        if (draw_frame()) ++frame_;
    }
    sync_.wait_all();
    if (!options_.screenshot.empty()) take_screenshot(options_.screenshot);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char timing[96];
    std::snprintf(timing, sizeof timing, " in %.2f s (%.1f ms a frame, %u in flight)", seconds,
                  frame_ ? 1000.0 * seconds / double(frame_) : 0.0, sync_.frames_in_flight());
    log("done, " + std::to_string(frame_) + " frames" + timing);
}

void Viewer::rebuild(const render::RenderSettings& settings, const render::ShaderCode& code,
                     std::unique_ptr<scene::Scene> posed, bool take_over) {
    const render::FrameOutput output{[this](graph::Graph& g, graph::ImageHandle radiance) {
        const glm::uvec2 size = swapchain_.size();
        const graph::ImageHandle shown = panel_renderer_.add(g, present_.add(g, radiance, {size.x, size.y}));
        if (capture_) capture_->add(g, shown);
    }, options_.frames_in_flight};
    sync_.wait_all();  // the frames in flight use the old renderer's resources
    // The new renderer takes over the old one's pipelines where they fit, and
    // its probes' light where the grid is the same (Renderer's `replaced`).
    auto next = std::make_unique<render::Renderer>(context_, posed ? *posed : *scene_, settings, output, code,
                                                   take_over ? renderer_.get() : nullptr);
    if (!posed) {  // a pose repeats the notes of the first
        for (const std::string& note : next->notes()) log("note: " + note);
    }
    renderer_ = std::move(next);
    if (posed) scene_ = std::move(posed);  // after the renderer that drew the old one is gone
}

void Viewer::change_settings(render::RenderSettings settings) {
    settings.size = swapchain_.size();
    settings.camera = camera_.pose();
    settings.light_position = light_;
    render::RenderSettings shown = renderer_->settings();
    shown.show = settings.show;
    shown.camera = settings.camera;
    if (shown == settings) {  // only the debug views: the probes keep what they converged to
        sync_.wait_all();
        renderer_->set_show(settings.show);
        const std::string views = render::show_text(settings.show);
        log(views.empty() ? std::string("showing no debug view") : "showing " + views);
        return;
    }
    try {
        rebuild(settings, code_);
        log(describe(*renderer_));
    } catch (const std::invalid_argument& e) {
        log(std::string("cannot use these settings: ") + e.what());
    }
}

void Viewer::apply(Action action) {
    const float scene_size = glm::length(scene_->bounds.extent());
    switch (action) {
    case Action::fly_forward: camera_.fly({0, 0, 1}); break;
    case Action::fly_back: camera_.fly({0, 0, -1}); break;
    case Action::fly_left: camera_.fly({-1, 0, 0}); break;
    case Action::fly_right: camera_.fly({1, 0, 0}); break;
    case Action::fly_up: camera_.fly({0, 1, 0}); break;
    case Action::fly_down: camera_.fly({0, -1, 0}); break;
    case Action::reset_camera: camera_.reset(); break;
    case Action::light_left: case Action::light_right: case Action::light_away:
    case Action::light_near: case Action::light_up: case Action::light_down:
        light_ = light_.value_or(scene_->lights.front().position) + light_step(action) * scene_size;
        change_settings(renderer_->settings());
        break;
    case Action::reset_light:
        light_.reset();
        change_settings(renderer_->settings());
        break;
    case Action::screenshot:
        take_screenshot(options_.screenshot.empty()
                            ? std::filesystem::path("xilight-view-" + std::to_string(++screenshots_) + ".png")
                            : options_.screenshot);
        break;
    case Action::play_animation: toggle_playing(); break;
    case Action::toggle_panel: panel_.toggle(); break;
    case Action::quit: window_.close(); break;
    default:
        change_settings(adjusted(renderer_->settings(), action, renderer_->radius(), renderer_->ambient(),
                                 context_.max_image_dimension()));
        break;
    }
}

void Viewer::handle_input() {
    for (const InputEvent& e : window_.take_input()) {
        switch (e.kind) {
        case InputEvent::Kind::key:
            if (const auto action = action_for_glfw_key(e.key); action && !panel_.wants_keyboard()) apply(*action);
            break;
        case InputEvent::Kind::drag:
            if (!panel_.wants_mouse()) camera_.orbit(0.3f * e.delta.x, 0.3f * e.delta.y);
            break;
        case InputEvent::Kind::scroll:
            if (!panel_.wants_mouse()) camera_.zoom(e.delta.y);
            break;
        }
    }
}

void Viewer::run_script_events() {
    while (next_event_ < options_.script.size() && options_.script[next_event_].frame <= frame_) {
        const ScriptEvent& e = options_.script[next_event_++];
        switch (e.kind) {
        case ScriptEvent::Kind::orbit: camera_.orbit(e.amount.x, e.amount.y); break;
        case ScriptEvent::Kind::zoom: camera_.zoom(e.amount.x); break;
        case ScriptEvent::Kind::key:
            log("key " + e.name);
            apply(*action_for_key(e.name));
            break;
        case ScriptEvent::Kind::resize: {
            const glm::uvec2 size(e.amount);
            if (!window_.resize(size, 2.0)) {
                log("the window did not take the size " + std::to_string(size.x) + "x" + std::to_string(size.y));
            }
            resize_to(window_.framebuffer_size());
            break;
        }
        case ScriptEvent::Kind::screenshot: take_screenshot(e.name); break;
        case ScriptEvent::Kind::time:
            if (!animation()) {
                log("time " + exact(e.seconds) + ": the scene has no animation");
                break;
            }
            playing_ = false;
            show_pose(e.seconds);
            log("paused the animation at " + exact(animation_seconds_) + " s");
            break;
        case ScriptEvent::Kind::capture: start_capture(e.name); break;
        case ScriptEvent::Kind::append: {
            const std::filesystem::path file = options_.shaders / e.name;
            std::ofstream(file, std::ios::app) << e.text << '\n';
            log("appended '" + e.text + "' to " + file.string());
            break;
        }
        }
    }
}

void Viewer::reload_shaders() {
    if (!reloader_) return;
    std::optional<ShaderReload> reload = reloader_->poll();
    if (!reload) return;
    if (!reload->code) {
        shader_errors_ = reload->errors;
        log("shader error, the last good shaders keep running:\n" + reload->errors);
        return;
    }
    try {
        rebuild(renderer_->settings(), *reload->code, nullptr, false);
        code_ = std::move(*reload->code);
        shader_errors_.clear();
        log("shaders reloaded from " + reloader_->folder().string());
    } catch (const graph::VulkanError& e) {
        shader_errors_ = e.what();
        log(std::string("shader error, the last good shaders keep running: ") + e.what());
    }
}

void Viewer::start_capture(const std::filesystem::path& file) {
    if (!swapchain_.can_copy()) {
        log("cannot capture " + file.string() + ": the window's images cannot be copied");
        return;
    }
    capture_.emplace(context_, swapchain_.size(), swapchain_.format());
    capture_file_ = file;
    recompile_frame();
}

// The same size, with or without the capture pass.
void Viewer::recompile_frame() {
    sync_.wait_all();  // the frames in flight use the graph's resources
    renderer_->resize(swapchain_.size());
}

void Viewer::resize_to(glm::uvec2 size) {
    if (size.x == 0 || size.y == 0) return;  // minimised: nothing to draw on
    swapchain_.recreate(size);
    if (capture_) capture_.emplace(context_, swapchain_.size(), swapchain_.format());
    recompile_frame();
    log("window " + std::to_string(swapchain_.size().x) + "x" + std::to_string(swapchain_.size().y) +
        ": swapchain recreated, frame graph recompiled");
}

bool Viewer::draw_frame() {
    const glm::uvec2 size = window_.framebuffer_size();
    if (size.x == 0 || size.y == 0) {
        window_.wait();
        return false;
    }
    if (size != swapchain_.size()) resize_to(size);
    const std::uint32_t slot = sync_.begin_frame();  // the frame that last used this slot has finished
    const std::optional<std::uint32_t> index = swapchain_.acquire(sync_.acquired(slot));
    if (!index) {
        resize_to(window_.framebuffer_size());
        return false;
    }
    renderer_->set_camera(camera_.pose());
    present_.target(renderer_->frame_graph(), swapchain_.image(*index), swapchain_.view(*index));
    const PanelRequest request = panel_.build(panel_view());
    sync_.submit(slot, [&](VkCommandBuffer cmd) { renderer_->record(cmd); }, swapchain_.rendered(*index));
    const bool current = swapchain_.present(*index);
    if (const auto latest = renderer_->frame_graph().latest_timings()) timings_ = latest->passes;
    if (capture_) {
        sync_.wait_all();  // the capture's copy is in the frame just submitted
        capture_->write(capture_file_);
        log("captured the window into " + capture_file_.string());
        capture_.reset();
        recompile_frame();
    }

    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_frame_).count();
    last_frame_ = now;
    fps_ = fps_ == 0.0 ? 1.0 / seconds : 0.9 * fps_ + 0.1 / seconds;
    if (frame_ % 16 == 0) {
        char title[96];
        std::snprintf(title, sizeof title, "xilight view: %s, %.1f fps",
                      render::technique_name(renderer_->settings().technique).data(), fps_);
        window_.set_title(title);
    }
    if (request.settings) change_settings(*request.settings);
    if (request.screenshot) apply(Action::screenshot);
    if (!current) resize_to(window_.framebuffer_size());
    return true;
}

void Viewer::take_screenshot(std::filesystem::path file) {
    render::RenderSettings settings = renderer_->settings();
    settings.camera = camera_.pose();
    const Screenshot shot = save_screenshot(context_, *scene_, options_.scene_file, settings, options_.display, code_, file);
    log("wrote " + shot.image.string() + " and " + shot.command_file.string() + " (its xilight render command line" +
        (code_ == render::ShaderCode::built_in() ? ")" : "; it renders with the built-in shaders, not the reloaded ones)"));
}

const scene::Animation* Viewer::animation() const {
    if (!options_.pose_at || scene_->contents.animations.empty()) return nullptr;
    return &scene_->contents.animations[scene_->pose ? std::size_t(scene_->pose->animation) : 0];
}

void Viewer::toggle_playing() {
    const scene::Animation* a = animation();
    if (!a) {
        log("the scene has no animation to play");
        return;
    }
    playing_ = !playing_;
    last_advance_ = std::chrono::steady_clock::now();
    // A default camera frames each pose anew; a played animation is seen from where it started.
    if (playing_ && !camera_.pose() && scene_->cameras.empty()) camera_.hold(render::pose_of(scene_->camera));
    log((playing_ ? "playing " : "paused ") + a->name + " at " + exact(animation_seconds_) + " s");
}

void Viewer::advance_animation() {
    if (!playing_) return;
    const auto now = std::chrono::steady_clock::now();
    const double step = std::chrono::duration<double>(now - last_advance_).count();
    last_advance_ = now;
    const double length = animation()->seconds;
    const double seconds = length > 0.0 ? std::fmod(animation_seconds_ + step, length) : 0.0;  // it loops
    if (scene_->pose && seconds == animation_seconds_) return;  // one key: nothing moves
    show_pose(seconds);
}

void Viewer::show_pose(double seconds) {
    std::unique_ptr<scene::Scene> posed;
    try {
        posed = std::make_unique<scene::Scene>(options_.pose_at(seconds));
    } catch (const std::exception& e) {
        playing_ = false;
        log(std::string("cannot pose the animation at ") + exact(seconds) + " s, paused: " + e.what());
        return;
    }
    // Render space is centred on each pose: the camera and the light stay where they were in the file's world.
    const glm::vec3 shift(scene_->origin - posed->origin);
    if (shift != glm::vec3(0.0f)) {
        camera_.shift(shift);
        if (light_) *light_ += shift;
    }
    render::RenderSettings settings = renderer_->settings();
    settings.camera = camera_.pose();
    settings.light_position = light_;
    try {
        rebuild(settings, code_, std::move(posed));
        animation_seconds_ = seconds;
    } catch (const std::exception& e) {
        // The replaced renderer gave up its pipelines: make the last pose's afresh.
        playing_ = false;
        log(std::string("cannot render the pose at ") + exact(seconds) + " s, paused: " + e.what());
        rebuild(settings, code_);
    }
}

PanelView Viewer::panel_view() const {
    PanelView v;
    v.settings = renderer_->settings();
    v.settings.camera = camera_.pose();
    v.radius = renderer_->radius();
    v.ambient = renderer_->ambient();
    v.max_shadow_map = context_.max_image_dimension();
    v.fps = fps_;
    v.timings = timings_;
    v.light_position = light_.value_or(scene_->lights.front().position);
    v.origin = scene_->origin;
    if (const scene::Animation* a = animation()) {
        char text[160];
        std::snprintf(text, sizeof text, "%s at %.3f of %.3f s, %s (SPACE)", a->name.c_str(), animation_seconds_,
                      a->seconds, playing_ ? "playing" : "paused");
        v.animation = text;
    }
    v.swapchain = format_name(swapchain_.format()) + (swapchain_.is_srgb() ? ", hardware sRGB" : ", shader sRGB");
    v.shaders = code_ == render::ShaderCode::built_in() ? "built in" : "reloaded from " + reloader_->folder().string();
    v.shader_errors = shader_errors_;
    v.gi = renderer_->gi_report();
    return v;
}

}  // namespace xilight::view
