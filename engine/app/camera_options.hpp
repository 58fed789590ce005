// The camera options of `render` and `view` once the scene is loaded:
// --camera-position alone aims at the centre of the scene's bounds,
// --camera-target alone looks from the scene camera's position, --fit frames
// the bounds from the view direction, and --camera-up and --fov adjust
// whichever camera results.
#pragma once

#include "app/render_command.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <optional>
#include <string>

namespace xilight::app {

// "X,Y,Z" of finite numbers.
std::optional<glm::vec3> parse_point(const std::string& text);

// The message of a camera option that does not parse (exit_usage), before
// the scene is read.
std::optional<std::string> camera_option_error(const RenderOptions& options);

// Sets options.settings.camera from the camera options and the scene.
// Throws std::invalid_argument for a camera they leave undefined.
void complete_camera(RenderOptions& options, const scene::Scene& scene);

}  // namespace xilight::app
