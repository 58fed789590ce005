#include "render/camera_pose.hpp"

#include <algorithm>

namespace xilight::render {

scene::Camera camera_for(const scene::Scene& scene, const std::optional<CameraPose>& pose) {
    if (!pose) return scene.camera;
    scene::Camera camera = scene.camera;
    camera.position = pose->position;
    camera.forward = glm::normalize(pose->target - pose->position);
    const glm::vec3 right = glm::normalize(glm::cross(camera.forward, pose->up));
    camera.up = glm::cross(right, camera.forward);
    camera.yfov = glm::radians(pose->yfov_degrees);
    camera.ymag = pose->ymag;
    const float reach = glm::distance(pose->position, scene.bounds.center()) + glm::length(scene.bounds.extent());
    camera.zfar = std::max(scene.camera.zfar, reach);
    camera.is_default = false;
    return camera;
}

CameraPose pose_of(const scene::Camera& camera) {
    return {camera.position, camera.position + camera.forward, camera.up, glm::degrees(camera.yfov), camera.ymag};
}

}  // namespace xilight::render
