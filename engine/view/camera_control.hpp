// The viewer's camera: orbit around a point in front of it, zoom, fly, and
// back to the scene's camera. Its pose is what `render --camera-*` takes.
#pragma once

#include "render/settings.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <optional>

namespace xilight::view {

class CameraControl {
public:
    // Starts at `initial` when given (view --camera-*), else at the scene's camera.
    CameraControl(const scene::Scene& scene, const std::optional<render::CameraPose>& initial);

    // Turns the camera around its target: yaw about +y, pitch towards the
    // poles (stopping 1 degree short of them). Degrees.
    void orbit(float yaw_degrees, float pitch_degrees);
    // Closer to the target (steps > 0) or away; each step is 10% of the distance
    // (of an orthographic view's height: moving nearer would change nothing).
    void zoom(float steps);
    // Moves camera and target together; x right, y up, z forward, in steps of
    // 5% of the scene's size.
    void fly(glm::vec3 steps);
    void reset();  // the scene's camera again
    // Stays at `pose` (the scene's camera as it is now), as if moved there.
    void hold(const render::CameraPose& pose);
    // Render space moved by -`by` (a new pose's origin): the same place in the file's world.
    void shift(glm::vec3 by);

    // nullopt until the camera moves and after reset(): the scene's camera as
    // the file has it, so the image is the one `render` makes without camera options.
    std::optional<render::CameraPose> pose() const;

private:
    render::CameraPose start_;  // the scene's camera, its target on the view ray nearest the scene's centre
    render::CameraPose pose_;
    float scene_size_;
    bool moved_ = false;
};

}  // namespace xilight::view
