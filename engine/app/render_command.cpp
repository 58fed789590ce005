#include "app/render_command.hpp"

#include "view/render_command_line.hpp"

#include "app/camera_options.hpp"
#include "app/console.hpp"
#include "app/exit_codes.hpp"
#include "app/failure.hpp"
#include "app/option_checks.hpp"
#include "app/path_checks.hpp"
#include "app/progress.hpp"
#include "app/render_report.hpp"
#include "app/stats.hpp"
#include "gpu/context.hpp"
#include "image/atomic_file.hpp"
#include "image/image_io.hpp"
#include "render/frame/debug_views.hpp"
#include "render/frame_uniforms.hpp"
#include "render/options.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "view/render_command_line.hpp"
#include "xilight/graph/debug.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

namespace xilight::app {
namespace {

std::optional<glm::uvec2> parse_size(const std::string& text) {
    // At most 9 digits each, so that a value cannot wrap around as %u would.
    char w[10] = {}, h[10] = {}, extra = 0;
    if (std::sscanf(text.c_str(), "%9[0-9]%*1[xX]%9[0-9]%c", w, h, &extra) != 2) return std::nullopt;
    return glm::uvec2(std::stoul(w), std::stoul(h));
}

// Checked before anything is rendered, so that a run which cannot write all
// of its outputs replaces none of them.
std::optional<std::string> unwritable_outputs(const RenderOptions& o) {
    for (const std::filesystem::path& output : {o.output, o.stats, o.dot}) {
        if (output.empty()) continue;
        if (auto error = image::unwritable_target(output)) return error;
    }
    return std::nullopt;
}

// Missing, not a regular file (a folder; a FIFO, whose opening would block)
// or unreadable.
std::optional<std::string> unreadable_scene(const std::filesystem::path& scene) {
    std::error_code ec;
    const auto status = std::filesystem::status(scene, ec);
    if (!std::filesystem::exists(status)) return scene.string() + ": cannot open the file: no such file";
    if (!std::filesystem::is_regular_file(status)) return scene.string() + ": cannot open the file: not a regular file";
    if (!std::ifstream(scene)) return scene.string() + ": cannot open the file";
    return std::nullopt;
}

std::optional<glm::vec3> parse_ambient(const std::string& text) {
    float r = 0, g = 0, b = 0;
    char extra = 0;
    if (std::sscanf(text.c_str(), "%f,%f,%f%c", &r, &g, &b, &extra) == 3) return glm::vec3(r, g, b);
    if (std::sscanf(text.c_str(), "%f%c", &r, &extra) == 1) return glm::vec3(r);
    return std::nullopt;
}

}  // namespace

void add_scene_options(CLI::App& cmd, RenderOptions& o) {
    cmd.add_option("scene", o.scene, "glTF 2.0 scene (.gltf or .glb)")->required();
    // The names and their help from render's tables (settings.hpp), as "NAME: HELP; NAME: HELP".
    auto choices = [](const auto& table, std::string help, std::vector<std::string>& names) {
        for (const auto& row : table) {
            help += std::string(names.empty() ? " " : "; ") + row.name + ": " + row.help;
            names.push_back(row.name);
        }
        return help;
    };
    std::vector<std::string> techniques, indirect;
    const std::string technique_help = choices(render::technique_names(), "How the direct light is shadowed.", techniques);
    cmd.add_option("--technique", o.technique, technique_help)->check(CLI::IsMember(techniques))->capture_default_str();
    const std::string indirect_help = choices(render::indirect_names(), "The light after the first bounce.", indirect);
    cmd.add_option("--indirect", o.indirect, indirect_help)->check(CLI::IsMember(indirect))->capture_default_str();
    cmd.add_option("--sky", o.sky,
                   "Radiance, one value or R,G,B, of the sky that rays leaving the scene see: the background, and "
                   "with --indirect probes light from every direction the scene leaves open; default 0, or 0.25 for "
                   "a scene without lights of its own (lit by the default sun and sky)");
    std::string views = "Debug views to draw into the image, comma-separated.";
    for (const render::DebugView& view : render::debug_views()) {
        views += std::string(" ") + view.name + ": " + view.help + (view.needs_probes ? " (with --indirect probes)." : ".");
    }
    cmd.add_option("--show", o.settings.show, views)
        ->delimiter(',')
        ->type_name("VIEW,...")
        ->check(CLI::Validator([](std::string& name) { return render::show_problem({name}).value_or(""); }, "VIEW",
                               "a debug view"));
    // The numeric settings, each as its row of the option table says.
    for (const render::RenderOption& option : render::render_options()) {
        CLI::Option* added = cmd.add_option_function<double>(
            "--" + std::string(option.name), [&o, &option](double value) { option.set(o.settings, value); },
            std::string(option.help));
        added->type_name(option.values == render::OptionValues::number ? "FLOAT" : "UINT");
        added->check(option_check(option));
        if (const auto value = option.get(render::RenderSettings{})) added->default_str(option.spelled(*value));
    }
    cmd.add_option("--size", o.size, "Image size WIDTHxHEIGHT")->capture_default_str();
    cmd.add_option("--ambient", o.ambient,
                   "Constant ambient irradiance, one value or R,G,B; default: derived from the scene's emitted "
                   "power, areas and reflectances");
    cmd.add_option("--time", o.pose.seconds,
                   "Pose the file's animation (--animation) at this time in seconds: its node transforms, skins and "
                   "morph weights, as they are then; past its end it holds its last keys. Default: the scene at rest")
        ->check(number_in(0.0, 1e9, "from 0 to 1e9"));
    cmd.add_option("--animation", o.pose.animation,
                   "The animation --time poses: its name or its index; default: the first (at 0 s without --time)");
    cmd.add_option("--camera", o.camera,
                   "The file's camera to look through: its index among the file's perspective cameras, in node "
                   "order, or its name (the camera's, else its node's); default: the first");
    cmd.add_option("--camera-position", o.camera_position,
                   "Camera position X,Y,Z in scene units; default: the scene's camera");
    cmd.add_option("--camera-target", o.camera_target,
                   "Point X,Y,Z the camera looks at; default: the centre of the scene's bounds");
    cmd.add_flag("--fit", o.fit,
                 "Frame the scene's bounds: keep the view direction, up and field of view, move the camera so "
                 "the whole scene fits the image");
    cmd.add_option("--camera-up", o.camera_up, "Camera up direction X,Y,Z; default: the scene camera's");
    cmd.add_option("--fov", o.fov,
                   "Vertical field of view in degrees (a perspective camera, whichever the scene's is); default: the "
                   "scene camera's")
        ->check(number_in(0.01, 179.0, "from 0.01 to 179"));
    cmd.add_option("--orthographic", o.orthographic,
                   "Look through an orthographic camera whose view is twice this many scene units tall (glTF's ymag; "
                   "the width follows the image), from the camera's place and direction; with --fit, the height that "
                   "frames the scene")
        ->check(number_in(1e-30, 1e18, "> 0, at most 1e18"));
    cmd.add_option("--light-position", o.light_position,
                   "Move the scene's first light to X,Y,Z (an area light's emitter with it; a directional light "
                   "then shines from there towards the scene's centre)");
    cmd.add_option("--exposure", o.exposure,
                    "Exposure in EV for PNG and JPEG: radiance times 2^EV before the tone curve; EXR, TIFF and HDR "
                    "stay linear radiance")
        ->check(number_in(-64.0, 64.0, "from -64 to 64"))
        ->capture_default_str();
    cmd.add_option("--tonemap", o.tonemap,
                    "Tone curve for PNG and JPEG: none (clip at 1), khr-neutral (Khronos PBR Neutral) or aces; "
                    "default: khr-neutral for a scene that brings no light of its own, none for one that does "
                    "(radiance in physical units stays comparable)")
        ->check(CLI::IsMember({"none", "khr-neutral", "aces"}));
    cmd.add_option("--device", o.device,
                   "Vulkan device: index or part of its name (overrides XILIGHT_DEVICE); default: the first "
                   "discrete or integrated GPU, else the first device (lavapipe)");
    cmd.add_flag("--validate", o.validate,
                 "Enable the Vulkan validation layers with synchronization validation; exit 3 if they report");
}

CLI::App* add_render_command(CLI::App& app, RenderOptions& o) {
    CLI::App* cmd = app.add_subcommand("render", "Render a glTF scene to an image, offscreen");
    add_scene_options(*cmd, o);
    cmd->add_option("-o,--output", o.output,
                    "Output image: .png, .jpg (sRGB, 8-bit), .exr, .tif, .hdr (linear float radiance); - for "
                    "standard output")
        ->required();
    cmd->add_option("--format", o.format,
                    "Image format (" + std::string(image::format_names) + "); default: -o's extension, PNG for -");
    cmd->add_option("--stats", o.stats, "Write settings, device and per-pass GPU milliseconds as JSON");
    cmd->add_option("--dot", o.dot, "Write the frame's render graph as Graphviz");
    cmd->add_option("--repeat", o.repeat, "Execute the frame this many times; timings are medians")
        ->check(whole_number_in(1, 100000, "from 1 to 100000"))
        ->capture_default_str();
    return cmd;
}

std::optional<std::string> parse_scene_options(RenderOptions& o) {
    const auto size = parse_size(o.size);
    if (!size) return "--size: expected WIDTHxHEIGHT, got '" + o.size + "'";
    o.settings.size = *size;
    o.settings.technique = *render::parse_technique(o.technique);
    if (!o.ambient.empty()) {
        o.settings.ambient = parse_ambient(o.ambient);
        if (!o.settings.ambient) return "--ambient: expected a number or R,G,B, got '" + o.ambient + "'";
    }
    o.settings.indirect = *render::parse_indirect(o.indirect);
    if (!o.sky.empty()) {
        const auto sky = parse_ambient(o.sky);
        if (!sky) return "--sky: expected a number or R,G,B, got '" + o.sky + "'";
        o.settings.sky = *sky;
    }
    if (const auto error = camera_option_error(o)) return error;
    if (!o.light_position.empty() && !parse_point(o.light_position)) {
        return "--light-position: expected X,Y,Z, got '" + o.light_position + "'";
    }
    return std::nullopt;
}

int load_scene(const std::filesystem::path& file, scene::Scene& scene, const scene::LoadOptions& options) {
    if (const auto error = unreadable_scene(file)) return fail(exit_no_input, *error);
    try {
        scene = scene::load_gltf(file, options);
    } catch (const scene::SceneError& e) {
        return fail(exit_bad_scene, e.what());
    } catch (const scene::PoseError& e) {
        return fail(exit_usage, file.string() + ": " + e.what());
    }
    for (const std::string& w : scene.warnings) warning(w);
    if (scene.pose) {
        const scene::Animation& animation = scene.contents.animations[std::size_t(scene.pose->animation)];
        detail("pose: " + animation.name + " at " + view::exact(scene.pose->seconds) + " s (its keys end at " +
               view::exact(animation.seconds) + " s)");
    }
    if (scene.origin != glm::dvec3(0.0)) {
        const glm::dvec3& o = scene.origin;
        detail("render space: the file's coordinates less " + view::exact(o.x) + ", " + view::exact(o.y) + ", " +
               view::exact(o.z) + " (the scene lies far from its file's origin; single precision holds it near zero)");
    }
    return exit_ok;
}

image::Display resolve_display(const RenderOptions& o, const scene::Scene& scene) {
    // Scenes that bring their own lights are in physical units: their PNG
    // stays the radiance, clipped. One lit only by the loader's default light
    // is a model to look at, as a glTF viewer shows it.
    const bool own_light = std::any_of(scene.lights.begin(), scene.lights.end(),
                                       [](const scene::Light& light) { return !light.is_default; });
    const image::ToneCurve fallback = own_light ? image::ToneCurve::none : image::ToneCurve::khr_neutral;
    return {o.exposure, o.tonemap.empty() ? fallback : *image::parse_tone_curve(o.tonemap)};
}

int run_render(RenderOptions& o) {
    if (const auto error = parse_scene_options(o)) return fail(exit_usage, *error);
    const std::optional<image::Format> format = image::parse_format(o.format);
    if (!o.format.empty() && !format) {
        return fail(exit_usage, "--format: expected " + std::string(image::format_names) + ", got '" + o.format + "'");
    }
    try {
        image::format_for(o.output, format);
    } catch (const image::ImageError& e) {
        return fail(exit_usage, e.what());
    }
    if (const auto error = same_file_twice({{"the scene", o.scene}, {"-o", o.output}, {"--stats", o.stats}, {"--dot", o.dot}})) {
        return fail(exit_usage, *error);
    }
    if (const auto error = unwritable_outputs(o)) return fail(exit_cannot_write, *error);
    Progress progress("loading " + o.scene.filename().string());
    scene::Scene scene;
    if (const int code = load_scene(o.scene, scene, {.pose = o.pose}); code != exit_ok) return code;
    o.display = resolve_display(o, scene);
    if (o.sky.empty()) o.settings.sky = scene.default_sky;
    try {
        choose_camera(o, scene);
        complete_placement(o, scene);
    } catch (const std::invalid_argument& e) {
        return fail(exit_usage, e.what());
    }

    std::optional<gpu::Context> context;
    try {
        context.emplace(gpu::ContextOptions{.validation = o.validate, .device = o.device});
    } catch (const std::exception& e) {
        return fail(exit_no_device, e.what());
    }
    inform("device: " + context->device_name() + " (" + context->driver_info() + ")");

    try {
        progress.step("preparing the renderer");
        render::Renderer renderer(*context, scene, o.settings);
        for (const std::string& n : renderer.notes()) note(n);
        progress.step("rendering " + rendering_summary(renderer, o.repeat));
        const render::FrameResult frame = renderer.render(o.repeat);
        report_render(renderer, frame);
        progress.step("writing " + image::describe(o.output));
        image::OutputFiles outputs;  // all of them, or none
        outputs.add_image(o.output, frame.size, frame.rgba, format, o.display);
        if (!o.stats.empty()) outputs.add_text(o.stats, stats_json(o, *context, renderer, frame));
        if (!o.dot.empty()) {
            outputs.add_text(o.dot, graph::to_dot(renderer.frame_graph().graph(), renderer.frame_graph().plan()));
        }
        outputs.commit();
    } catch (...) {
        return fail_with_current_exception(exit_bad_scene);  // e.g. a scene the device cannot hold
    }
    if (o.validate && context->validation_messages() > 0) {
        return fail(exit_validation, std::to_string(context->validation_messages()) + " validation messages");
    }
    inform("wrote " + image::describe(o.output));
    return exit_ok;
}

}  // namespace xilight::app
