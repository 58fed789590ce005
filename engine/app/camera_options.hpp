// The camera and light options of `render` and `view` once the scene is
// loaded. Points are given in the file's world space and kept in render
// space (scene::Scene::origin). --camera-position alone aims at the centre of
// the scene's bounds, --camera-target alone looks from the scene camera's
// position, and either stands the camera upright (+y up); --fit frames the
// bounds from the view direction, and --camera-up, --fov and --orthographic
// adjust whichever camera results (--fov makes it perspective,
// --orthographic orthographic).
#pragma once

#include "app/render_command.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <optional>
#include <string>

namespace xilight::app {

// "X,Y,Z" of finite numbers, read in double precision: a point far from the
// origin keeps its digits until render space's origin is subtracted.
std::optional<glm::dvec3> parse_point(const std::string& text);

// The message of a camera option that does not parse (exit_usage), before
// the scene is read.
std::optional<std::string> camera_option_error(const RenderOptions& options);

// With --camera, makes the camera it names the scene's camera (a default sun
// follows it) and the settings' camera. Throws std::invalid_argument naming
// the cameras the scene has.
void choose_camera(RenderOptions& options, scene::Scene& scene);

// Sets options.settings.camera and .light_position, in render space, from the
// options and the scene, and frames a default camera for the image's aspect
// ratio. Throws std::invalid_argument for a camera they leave undefined.
void complete_placement(RenderOptions& options, scene::Scene& scene);

}  // namespace xilight::app
