// `xilight view`: the scene in a window, rendered through the same frame
// graph as `render` with the swapchain image imported at its end, plus the
// controls, the panel, scripted events, screenshots and shader hot reload.
#pragma once

#include "gpu/context.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "view/camera_control.hpp"
#include "view/controls.hpp"
#include "view/frame_sync.hpp"
#include "view/panel.hpp"
#include "view/panel_renderer.hpp"
#include "view/present_pass.hpp"
#include "view/script.hpp"
#include "view/shader_reload.hpp"
#include "view/swapchain.hpp"
#include "view/window.hpp"
#include "view/window_capture.hpp"

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace xilight::view {

struct ViewerOptions {
    std::filesystem::path scene_file;
    render::RenderSettings settings;        // size: the window's first size
    std::optional<std::uint64_t> frames;    // stop after this many frames; default: when the window closes
    std::filesystem::path screenshot;       // written at the end, and by the screenshot key; empty: none at
                                            // the end, xilight-view-N.png for the key
    std::vector<ScriptEvent> script;
    std::filesystem::path shaders;          // the shaders/ folder to hot-reload from; empty: none
    bool prefer_srgb = true;                // an *_SRGB swapchain when the surface has one
    std::uint32_t frames_in_flight = 2;     // frames the GPU may work on while the next is recorded
    image::Display display;                 // exposure and tone curve: the window's and the screenshots' PNG
    // The file loaded again in the pose of its animation at a time (the
    // animation the scene was posed by, else its first); empty when the file
    // has no animations. Throws what the loader throws.
    std::function<scene::Scene(double seconds)> pose_at;
    bool play = false;                      // play the animation from the first frame
};

// The window's Vulkan surface, destroyed after everything drawn on it.
class Surface {
public:
    Surface(const Window& window, const gpu::Context& context);
    ~Surface();
    Surface(const Surface&) = delete;
    Surface& operator=(const Surface&) = delete;
    VkSurfaceKHR handle() const { return surface_; }

private:
    VkInstance instance_;
    VkSurfaceKHR surface_;
};

class Viewer {
public:
    // Throws std::runtime_error when the device cannot present to the window.
    Viewer(Window& window, const gpu::Context& context, scene::Scene scene, ViewerOptions options);
    ~Viewer();
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;

    void run();

private:
    void handle_input();
    void run_script_events();
    void apply(Action action);
    void change_settings(render::RenderSettings settings);
    // A new renderer for the settings; for `posed` (the scene in a new pose),
    // which it then shows. `take_over`: it takes the old renderer's pipelines
    // and probes' light where they fit (not for new shaders, which may fail
    // to build while the old renderer must keep running).
    void rebuild(const render::RenderSettings& settings, const render::ShaderCode& code,
                 std::unique_ptr<scene::Scene> posed = nullptr, bool take_over = true);
    void reload_shaders();
    void resize_to(glm::uvec2 size);
    void recompile_frame();
    void start_capture(const std::filesystem::path& file);
    bool draw_frame();
    void take_screenshot(std::filesystem::path file);
    // The animation: SPACE plays and pauses it, a script's `time` sets it.
    const scene::Animation* animation() const;
    void toggle_playing();
    void advance_animation();  // by the wall-clock time since the last frame, while playing
    void show_pose(double seconds);
    PanelView panel_view() const;
    void log(const std::string& message) const;

    Window& window_;
    const gpu::Context& context_;
    // Replaced by each new pose; the renderer draws it.
    std::unique_ptr<scene::Scene> scene_;
    ViewerOptions options_;
    Surface surface_;
    Swapchain swapchain_;
    FrameSync sync_;
    Panel panel_;
    PanelRenderer panel_renderer_;
    PresentPass present_;
    CameraControl camera_;
    std::optional<glm::vec3> light_;  // where the light was moved; nullopt: the scene's place
    std::optional<ShaderReloader> reloader_;
    render::ShaderCode code_;  // the running shaders
    std::string shader_errors_;
    std::optional<WindowCapture> capture_;  // set for the frame a `capture` event copies
    std::filesystem::path capture_file_;
    std::unique_ptr<render::Renderer> renderer_;
    std::uint64_t frame_ = 0;
    std::size_t next_event_ = 0;
    unsigned screenshots_ = 0;
    std::vector<graph::PassTiming> timings_;
    double animation_seconds_ = 0.0;  // the time shown
    bool playing_ = false;
    std::chrono::steady_clock::time_point last_advance_;
    double fps_ = 0.0;
    std::chrono::steady_clock::time_point last_frame_ = std::chrono::steady_clock::now();
};

}  // namespace xilight::view
