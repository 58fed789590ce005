// A camera given by where it is and what it looks at (--camera-position and
// the viewer's orbit and flight), and the scene camera it makes.
#pragma once

#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <optional>

namespace xilight::render {

// Where the camera is and what it looks at, instead of the scene's camera.
struct CameraPose {
    glm::vec3 position{0.0f};
    glm::vec3 target{0.0f, 0.0f, -1.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};  // need not be orthogonal to the view direction
    float yfov_degrees = 45.0f;      // vertical field of view
    float ymag = 0.0f;               // > 0: orthographic, half the view's height (scene::Camera::ymag)
    friend bool operator==(const CameraPose&, const CameraPose&) = default;
};

// The camera the frame is seen through: the scene's, or one at `pose`. A
// pose keeps the scene camera's near plane and moves the far plane out as far
// as the whole scene is from it, so that no zoom or flight clips the scene.
scene::Camera camera_for(const scene::Scene& scene, const std::optional<CameraPose>& pose);
// A pose that sees what `camera` sees (target one unit ahead).
CameraPose pose_of(const scene::Camera& camera);

}  // namespace xilight::render
