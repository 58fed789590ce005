#include "view/render_command_line.hpp"

#include "render/frame/debug_views.hpp"
#include "render/options.hpp"

#include <cstdio>
#include <cstdlib>

namespace xilight::view {
namespace {

std::string triple(glm::vec3 v) { return exact(v.x) + "," + exact(v.y) + "," + exact(v.z); }
std::string world_triple(glm::vec3 v, glm::dvec3 origin) {
    return exact_world(v.x, origin.x) + "," + exact_world(v.y, origin.y) + "," + exact_world(v.z, origin.z);
}

}  // namespace

std::string exact(float value) { return render::exact_text(value); }

std::string exact(double value) {
    char text[32];
    for (int digits = 6; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, value);
        if (std::strtod(text, nullptr) == value) break;
    }
    return text;
}

std::string exact_world(float render, double origin) {
    const double world = double(render) + origin;
    char text[32];
    for (int digits = 6; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, world);
        if (float(std::strtod(text, nullptr) - origin) == render) break;
    }
    return text;
}

std::string shell_quote(std::string_view text) {
    if (!text.empty() && text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                                "_-./,=+:@%") == std::string_view::npos) {
        return std::string(text);
    }
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

std::filesystem::path running_binary() {
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::path("xilight") : self;
}

std::string render_command_line(const std::filesystem::path& binary, const std::filesystem::path& scene,
                                const std::filesystem::path& output, const render::RenderSettings& s,
                                const image::Display& display, const glm::dvec3& origin,
                                const std::optional<scene::Pose>& pose) {
    // Paths absolute, so the line works from any folder; values after '=', so
    // that a negative number is not taken for an option.
    std::string line = shell_quote(binary.string()) + " render " +
                       shell_quote(std::filesystem::absolute(scene).string()) + " -o " +
                       shell_quote(std::filesystem::absolute(output).string());
    line += " --technique=" + std::string(render::technique_name(s.technique));
    line += " --indirect=" + std::string(render::indirect_name(s.indirect));
    line += " --size=" + std::to_string(s.size.x) + "x" + std::to_string(s.size.y);
    // Every number the frame reads that has a value (unset ones the renderer derives from the scene).
    for (const render::RenderOption& option : render::render_options()) {
        const std::optional<double> value = option.get(s);
        if (value && option.used(s)) line += " --" + std::string(option.name) + "=" + option.spelled(*value);
    }
    if (s.ambient) line += " --ambient=" + triple(*s.ambient);
    // Always: the scene's default sky need not be this one.
    line += " --sky=" + triple(s.sky);
    if (const std::string views = render::show_text(s.show); !views.empty()) line += " --show=" + views;
    if (pose) line += " --animation=" + std::to_string(pose->animation) + " --time=" + exact(pose->seconds);
    if (s.camera) {
        line += " --camera-position=" + world_triple(s.camera->position, origin) +
                " --camera-target=" + world_triple(s.camera->target, origin) +
                " --camera-up=" + triple(s.camera->up) +
                (s.camera->ymag > 0.0f ? " --orthographic=" + exact(s.camera->ymag) : " --fov=" + exact(s.camera->yfov_degrees));
    }
    if (s.light_position) line += " --light-position=" + world_triple(*s.light_position, origin);
    if (display.exposure != 0.0f) line += " --exposure=" + exact(display.exposure);
    line += " --tonemap=" + std::string(image::tone_curve_name(display.curve));
    return line;
}

}  // namespace xilight::view
