#include "app/camera_options.hpp"

#include "render/camera_pose.hpp"
#include "scene/scene_defaults.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace xilight::app {

std::optional<glm::dvec3> parse_point(const std::string& text) {
    double x = 0, y = 0, z = 0;
    char extra = 0;
    if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &x, &y, &z, &extra) != 3) return std::nullopt;
    // Finite in single precision too: directions and render-space points are floats.
    const double largest = std::numeric_limits<float>::max();
    for (double v : {x, y, z}) {
        if (!(std::abs(v) <= largest)) return std::nullopt;
    }
    return glm::dvec3(x, y, z);
}

std::optional<std::string> camera_option_error(const RenderOptions& o) {
    if (!o.camera_position.empty() && !parse_point(o.camera_position)) {
        return "--camera-position: expected X,Y,Z, got '" + o.camera_position + "'";
    }
    if (!o.camera_target.empty() && !parse_point(o.camera_target)) {
        return "--camera-target: expected X,Y,Z, got '" + o.camera_target + "'";
    }
    if (!o.camera_up.empty()) {
        const auto up = parse_point(o.camera_up);
        if (!up || glm::vec3(*up) == glm::vec3(0.0f)) return "--camera-up: expected a non-zero X,Y,Z, got '" + o.camera_up + "'";
    }
    if (o.fov > 0.0f && o.orthographic > 0.0f) return "--fov and --orthographic exclude each other: a camera has one lens";
    return std::nullopt;
}

namespace {

void complete_camera(RenderOptions& o, scene::Scene& scene) {
    if (scene.camera.is_default && o.settings.size.x != o.settings.size.y) {
        // The loader framed its default camera for a square image: frame it
        // for this one. It stays the default camera (--stats says so).
        const glm::vec2 size(o.settings.size);
        const scene::Camera& square = scene.camera;
        scene.camera = scene::framing_camera(scene.bounds, square.forward, square.up, square.yfov, size.x / size.y);
        scene.camera.is_default = true;
    }
    const scene::Camera& scene_camera = scene.camera;
    const bool placed = !o.camera_position.empty() || !o.camera_target.empty();
    if (placed) {
        const glm::vec3 position =
            o.camera_position.empty() ? scene_camera.position : scene.to_render(*parse_point(o.camera_position));
        const glm::vec3 target =
            o.camera_target.empty() ? scene.bounds.center() : scene.to_render(*parse_point(o.camera_target));
        if (position == target) {
            throw std::invalid_argument(
                o.camera_target.empty()     ? "--camera-position is the centre of the scene's bounds; give --camera-target too"
                : o.camera_position.empty() ? "--camera-target is the scene camera's position; give --camera-position too"
                                            : "--camera-target must differ from --camera-position");
        }
        o.settings.camera = render::CameraPose{.position = position, .target = target};
    } else if (o.fit || o.fov > 0.0f || o.orthographic > 0.0f || !o.camera_up.empty()) {
        o.settings.camera = render::pose_of(scene_camera);
    }
    if (!o.settings.camera) return;
    render::CameraPose& pose = *o.settings.camera;
    pose.up = o.camera_up.empty() ? scene_camera.up : glm::vec3(*parse_point(o.camera_up));
    // A camera placed anew stands upright: glTF's +y, not the tilt of the
    // file's camera (which would roll the image), unless it looks along +y.
    const glm::vec3 y_up(0.0f, 1.0f, 0.0f);
    if (placed && o.camera_up.empty() && glm::length(glm::cross(pose.target - pose.position, y_up)) > 0.0f) pose.up = y_up;
    pose.yfov_degrees = o.fov > 0.0f ? o.fov : glm::degrees(scene_camera.yfov);
    // The lens: --orthographic's, else perspective where --fov asks, else the scene camera's.
    pose.ymag = o.orthographic > 0.0f ? o.orthographic : o.fov > 0.0f ? 0.0f : scene_camera.ymag;
    if (glm::length(glm::cross(pose.target - pose.position, pose.up)) == 0.0f) {
        throw std::invalid_argument("--camera-up must not be parallel to the view direction");
    }
    if (o.fit) {
        const glm::vec2 size(o.settings.size);
        const glm::vec3 forward = pose.target - pose.position;
        const scene::Camera framed =
            pose.ymag > 0.0f ? scene::framing_orthographic_camera(scene.bounds, forward, pose.up, size.x / size.y)
                             : scene::framing_camera(scene.bounds, forward, pose.up, glm::radians(pose.yfov_degrees),
                                                     size.x / size.y);
        pose.position = framed.position;
        pose.target = scene.bounds.center();
        if (pose.ymag > 0.0f) pose.ymag = framed.ymag;
    }
}

}  // namespace

void choose_camera(RenderOptions& o, scene::Scene& scene) {
    if (o.camera.empty()) return;
    const auto& cameras = scene.cameras;
    auto chosen = std::find_if(cameras.begin(), cameras.end(), [&](const scene::Camera& c) { return c.name == o.camera; });
    if (chosen == cameras.end() && o.camera.find_first_not_of("0123456789") == std::string::npos && o.camera.size() < 9) {
        const std::size_t index = std::stoul(o.camera);
        if (index < cameras.size()) chosen = cameras.begin() + std::ptrdiff_t(index);
    }
    if (chosen == cameras.end()) {
        std::string known;
        for (std::size_t i = 0; i < cameras.size(); ++i) {
            known += (i ? ", " : "") + std::to_string(i) + (cameras[i].name.empty() ? "" : " '" + cameras[i].name + "'");
        }
        throw std::invalid_argument("--camera: the scene has no camera '" + o.camera + "'" +
                                    (cameras.empty() ? " (it has none of its own)"
                                                     : "; its cameras: " + known));
    }
    scene.camera = *chosen;
    // The default sun shines from behind the camera the image is seen through.
    if (scene.lights.size() == 1 && scene.lights.front().is_default) scene.lights.front() = scene::default_sun(scene.camera);
    o.settings.camera = render::pose_of(scene.camera);
}

void complete_placement(RenderOptions& o, scene::Scene& scene) {
    complete_camera(o, scene);
    if (!o.light_position.empty()) o.settings.light_position = scene.to_render(*parse_point(o.light_position));
}

}  // namespace xilight::app
