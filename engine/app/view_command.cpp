#include "app/view_command.hpp"

#include "app/camera_options.hpp"
#include "app/console.hpp"
#include "app/exit_codes.hpp"
#include "app/failure.hpp"
#include "app/option_checks.hpp"
#include "gpu/context.hpp"
#include "image/image_io.hpp"
#include "view/viewer.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace xilight::app {
namespace {

// The shaders the binary was built from, when they are still there.
std::filesystem::path default_shaders() {
    const std::filesystem::path source = XILIGHT_SHADERS_DIR;
    std::error_code error;
    return std::filesystem::is_directory(source, error) ? source : std::filesystem::path();
}

}  // namespace

CLI::App* add_view_command(CLI::App& app, ViewOptions& o) {
    CLI::App* cmd = app.add_subcommand("view", "Look at a glTF scene in a window and tune the technique live");
    add_scene_options(*cmd, o.render);
    cmd->add_option("--frames", o.frames, "Quit after this many frames (scripted runs); default: when the window closes");
    cmd->add_option("--screenshot", o.screenshot,
                    "Write the last frame here (.png or .exr) with FILE.sh, its `xilight render` command line; the "
                    "screenshot key writes here too (default for the key: xilight-view-N.png)");
    cmd->add_option("--script", o.script, "Timed input events, one per line: FRAME EVENT ARGS (docs/viewer.md)");
    cmd->add_option("--shaders", o.shaders,
                    "The shaders/ folder to watch and hot-reload; default: the source tree's, when it exists");
    cmd->add_flag("--no-hot-reload", o.no_hot_reload, "Do not watch any shaders folder");
    cmd->add_flag("--play", o.play,
                  "Play the animation (--animation's, else the first) from --time, looping; SPACE plays and pauses");
    cmd->add_option("--frames-in-flight", o.frames_in_flight,
                    "Frames the GPU may work on while the next is recorded, 1-3")
        ->check(whole_number_in(1, 3, "from 1 to 3"))
        ->capture_default_str();
    cmd->add_option("--swapchain", o.swapchain,
                    "srgb: an *_SRGB swapchain encodes (default, when the window has one); unorm: the present "
                    "shader encodes")
        ->check(CLI::IsMember({"srgb", "unorm"}))
        ->capture_default_str();
    return cmd;
}

int run_view(ViewOptions& o) {
    RenderOptions& r = o.render;
    if (const auto error = parse_scene_options(r)) return fail(exit_usage, *error);
    view::ViewerOptions options;
    if (!o.screenshot.empty()) {
        try {
            image::format_for(o.screenshot);
        } catch (const image::ImageError& e) {
            return fail(exit_usage, e.what());
        }
    }
    if (!o.script.empty()) {
        std::ifstream in(o.script);
        if (!in) return fail(exit_no_input, o.script.string() + ": cannot open the file");
        std::ostringstream text;
        text << in.rdbuf();
        try {
            options.script = view::parse_script(text.str(), o.script.string());
        } catch (const view::ScriptError& e) {
            return fail(exit_usage, e.what());
        }
    }
    const bool appends = std::any_of(options.script.begin(), options.script.end(), [](const view::ScriptEvent& e) {
        return e.kind == view::ScriptEvent::Kind::append;
    });
    if (appends && o.shaders.empty()) {
        return fail(exit_usage, "the script's append events need --shaders: they edit files in that folder");
    }
    if (!o.no_hot_reload) options.shaders = o.shaders.empty() ? default_shaders() : o.shaders;
    if (!options.shaders.empty() && !std::filesystem::is_directory(options.shaders)) {
        return fail(exit_no_input, options.shaders.string() + ": not a folder");
    }
    scene::Scene scene;
    if (const int code = load_scene(r.scene, scene, {.pose = r.pose}); code != exit_ok) return code;
    if (r.sky.empty()) r.settings.sky = scene.default_sky;
    try {
        choose_camera(r, scene);
        complete_placement(r, scene);
    } catch (const std::invalid_argument& e) {
        return fail(exit_usage, e.what());
    }
    options.scene_file = r.scene;
    options.settings = r.settings;
    options.settings.probes.progressive = true;  // one update per frame, converging over frames
    if (o.frames > 0) options.frames = o.frames;
    options.screenshot = o.screenshot;
    options.prefer_srgb = o.swapchain == "srgb";
    options.frames_in_flight = o.frames_in_flight;
    options.display = resolve_display(r, scene);
    if (!scene.contents.animations.empty()) {
        // Each pose is the file loaded again at that time, seen as render sees it (the chosen camera, the default sun).
        const std::string animation = std::to_string(scene.pose ? scene.pose->animation : 0);
        options.pose_at = [file = r.scene, animation, chooser = r](double seconds) {
            scene::Scene posed = scene::load_gltf(file, {.pose = {.seconds = seconds, .animation = animation}});
            RenderOptions copy = chooser;
            choose_camera(copy, posed);
            return posed;
        };
    } else if (o.play) {
        return fail(exit_usage, r.scene.string() + ": --play: the file has no animations");
    }
    options.play = o.play;

    std::optional<view::Window> window;
    std::optional<gpu::Context> context;
    try {
        window.emplace(r.settings.size, "xilight view: " + r.scene.filename().string());
        context.emplace(gpu::ContextOptions{.validation = r.validate,
                                            .device = r.device,
                                            .instance_extensions = window->instance_extensions(),
                                            .device_extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME}});
    } catch (const std::exception& e) {
        return fail(exit_no_device, e.what());
    }
    inform("device: " + context->device_name() + " (" + context->driver_info() + ")");
    try {
        view::Viewer viewer(*window, *context, std::move(scene), std::move(options));
        viewer.run();
    } catch (...) {
        return fail_with_current_exception(exit_no_device);  // e.g. view::WindowError: the window is gone
    }
    if (r.validate && context->validation_messages() > 0) {
        return fail(exit_validation, std::to_string(context->validation_messages()) + " validation messages");
    }
    return exit_ok;
}

}  // namespace xilight::app
