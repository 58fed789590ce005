// The `xilight render` command line that makes the image the viewer shows:
// every setting the viewer may have changed, floats with enough digits to
// read back bit for bit, so the render is the same image.
#pragma once

#include "image/display.hpp"
#include "render/settings.hpp"
#include "scene/scene.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace xilight::view {

// `binary` starts the line, so the script runs without xilight on PATH. The
// display is spelled out (its default depends on the scene). The settings'
// points are in render space; the line gives them in the file's world space,
// render space's `origin` (scene::Scene::origin) added back. A posed scene's
// animation is named by its index, with its time.
std::string render_command_line(const std::filesystem::path& binary, const std::filesystem::path& scene,
                                const std::filesystem::path& output, const render::RenderSettings& settings,
                                const image::Display& display = {}, const glm::dvec3& origin = glm::dvec3(0.0),
                                const std::optional<scene::Pose>& pose = std::nullopt);

// The absolute path of the program running now (/proc/self/exe), or "xilight"
// where it cannot be read.
std::filesystem::path running_binary();

// The shortest text that reads back as exactly `value` ("%.9g" at most; "%.17g" for a double).
std::string exact(float value);
std::string exact(double value);

// The shortest text of the world coordinate `render + origin` that reads
// back, less `origin` and rounded to float, as `render` (a render-space
// coordinate; scene::Scene::origin).
std::string exact_world(float render, double origin);

// `text` as one POSIX shell word.
std::string shell_quote(std::string_view text);

}  // namespace xilight::view
