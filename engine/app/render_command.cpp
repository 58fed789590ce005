#include "app/render_command.hpp"

#include "app/exit_codes.hpp"
#include "app/stats.hpp"
#include "gpu/context.hpp"
#include "image/image_io.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "xilight/graph/debug.hpp"

#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

namespace xilight::app {
namespace {

std::optional<glm::uvec2> parse_size(const std::string& text) {
    unsigned w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%u%c%u%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X')) return std::nullopt;
    return glm::uvec2(w, h);
}

std::optional<glm::vec3> parse_ambient(const std::string& text) {
    float r = 0, g = 0, b = 0;
    char extra = 0;
    if (std::sscanf(text.c_str(), "%f,%f,%f%c", &r, &g, &b, &extra) == 3) return glm::vec3(r, g, b);
    if (std::sscanf(text.c_str(), "%f%c", &r, &extra) == 1) return glm::vec3(r);
    return std::nullopt;
}

int fail(int code, const std::string& message) {
    std::fprintf(stderr, "xilight: %s\n", message.c_str());
    return code;
}

}  // namespace

CLI::App* add_render_command(CLI::App& app, RenderOptions& o) {
    CLI::App* cmd = app.add_subcommand("render", "Render a glTF scene to an image, offscreen");
    cmd->add_option("scene", o.scene, "glTF 2.0 scene (.gltf or .glb)")->required();
    cmd->add_option("-o,--output", o.output, "Output image: .png (sRGB, 8-bit) or .exr (linear float radiance)")
        ->required();
    cmd->add_option("--technique", o.technique,
                    "phong: constant ambient, no shadows; hard: plus a binary shadow-map test; "
                    "seed: the thesis's hemisphere-sampled shadow factor scaling ambient and diffuse")
        ->check(CLI::IsMember({"phong", "hard", "seed"}))
        ->capture_default_str();
    cmd->add_option("--samples", o.settings.samples, "N, points on the hemisphere per shadowed pixel (seed), 1-4096")
        ->check(CLI::Range(1u, 4096u))
        ->capture_default_str();
    cmd->add_option("--radius", o.radius,
                    "r, radius of the hemisphere in scene units (seed); default: 5% of the scene's largest extent")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--shadow-map", o.settings.shadow_map,
                    "Texels per side of each shadow map (512, 1024, 2048, ...); clamped to the device limit")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--size", o.size, "Image size WIDTHxHEIGHT")->capture_default_str();
    cmd->add_option("--ambient", o.ambient,
                    "Constant ambient irradiance, one value or R,G,B; default: derived from the scene's emitted "
                    "power, areas and reflectances");
    cmd->add_option("--stats", o.stats, "Write settings, device and per-pass GPU milliseconds as JSON");
    cmd->add_option("--dot", o.dot, "Write the frame's render graph as Graphviz");
    cmd->add_option("--repeat", o.repeat, "Execute the frame this many times; timings are medians")
        ->check(CLI::Range(1u, 100000u))
        ->capture_default_str();
    cmd->add_option("--device", o.device,
                    "Vulkan device: index or part of its name (overrides XILIGHT_DEVICE); default: the first "
                    "discrete or integrated GPU, else the first device (lavapipe)");
    cmd->add_flag("--validate", o.validate,
                  "Enable the Vulkan validation layers with synchronization validation; exit 3 if they report");
    return cmd;
}

int run_render(RenderOptions& o) {
    const auto size = parse_size(o.size);
    if (!size) return fail(exit_usage, "--size: expected WIDTHxHEIGHT, got '" + o.size + "'");
    o.settings.size = *size;
    o.settings.technique = *render::parse_technique(o.technique);
    if (o.radius >= 0.0f) o.settings.radius = o.radius;
    if (!o.ambient.empty()) {
        o.settings.ambient = parse_ambient(o.ambient);
        if (!o.settings.ambient) return fail(exit_usage, "--ambient: expected a number or R,G,B, got '" + o.ambient + "'");
    }
    try {
        image::format_for(o.output);
    } catch (const image::ImageError& e) {
        return fail(exit_usage, e.what());
    }
    if (!std::ifstream(o.scene)) return fail(exit_no_input, o.scene.string() + ": cannot open the file");

    scene::Scene scene;
    try {
        scene = scene::load_gltf(o.scene);
    } catch (const scene::SceneError& e) {
        return fail(exit_bad_scene, e.what());
    }
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "xilight: warning: %s\n", w.c_str());

    std::optional<gpu::Context> context;
    try {
        context.emplace(gpu::ContextOptions{.validation = o.validate, .device = o.device});
    } catch (const std::exception& e) {
        return fail(exit_no_device, e.what());
    }
    std::fprintf(stderr, "xilight: device: %s (%s)\n", context->device_name().c_str(), context->driver_info().c_str());

    try {
        render::Renderer renderer(*context, scene, o.settings);
        for (const std::string& n : renderer.notes()) std::fprintf(stderr, "xilight: note: %s\n", n.c_str());
        const render::FrameResult frame = renderer.render(o.repeat);
        image::write_image(o.output, frame.size, frame.rgba);
        if (!o.stats.empty()) image::write_text_file(o.stats, stats_json(o, *context, renderer, frame));
        if (!o.dot.empty()) {
            image::write_text_file(o.dot, graph::to_dot(renderer.frame_graph().graph(), renderer.frame_graph().plan()));
        }
    } catch (const std::invalid_argument& e) {
        return fail(exit_usage, e.what());
    } catch (const image::ImageError& e) {
        return fail(exit_cannot_write, e.what());
    } catch (const graph::VulkanError& e) {
        return fail(exit_vulkan, std::string("Vulkan error: ") + e.what());
    } catch (const std::runtime_error& e) {
        return fail(exit_bad_scene, e.what());
    }
    if (o.validate && context->validation_messages() > 0) {
        return fail(exit_validation, std::to_string(context->validation_messages()) + " validation messages");
    }
    std::fprintf(stderr, "xilight: wrote %s\n", o.output.string().c_str());
    return exit_ok;
}

}  // namespace xilight::app
