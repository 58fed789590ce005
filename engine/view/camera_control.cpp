#include "view/camera_control.hpp"

#include "render/camera_pose.hpp"

#include <algorithm>
#include <cmath>

namespace xilight::view {
namespace {

constexpr glm::vec3 world_up{0.0f, 1.0f, 0.0f};

}  // namespace

CameraControl::CameraControl(const scene::Scene& scene, const std::optional<render::CameraPose>& initial)
    : start_(render::pose_of(scene.camera)), scene_size_(std::max(glm::length(scene.bounds.extent()), 1e-6f)) {
    // Orbit about the scene's centre as seen from the camera: the point of the
    // view ray nearest to it, so the first drag does not jerk the view around.
    const glm::vec3 forward = scene.camera.forward;
    const float along = glm::dot(scene.bounds.center() - scene.camera.position, forward);
    start_.target = scene.camera.position + forward * std::max(along, 0.05f * scene_size_);
    // Orbits turn about +y (glTF's up), unless the camera looks straight along it.
    start_.up = std::abs(glm::dot(forward, world_up)) < 0.999f ? world_up : scene.camera.up;
    pose_ = initial.value_or(start_);
    moved_ = initial.has_value();
}

void CameraControl::orbit(float yaw_degrees, float pitch_degrees) {
    const glm::vec3 offset = pose_.position - pose_.target;
    const float distance = glm::length(offset);
    float polar = std::acos(std::clamp(offset.y / distance, -1.0f, 1.0f));
    float azimuth = std::atan2(offset.x, offset.z);
    polar = std::clamp(polar - glm::radians(pitch_degrees), glm::radians(1.0f), glm::radians(179.0f));
    azimuth -= glm::radians(yaw_degrees);
    pose_.position = pose_.target + distance * glm::vec3(std::sin(polar) * std::sin(azimuth), std::cos(polar),
                                                         std::sin(polar) * std::cos(azimuth));
    moved_ = true;
}

void CameraControl::zoom(float steps) {
    if (pose_.ymag > 0.0f) {  // orthographic: nearer changes nothing; the view narrows instead
        pose_.ymag = std::max(pose_.ymag * std::pow(0.9f, steps), 1e-6f * scene_size_);
        moved_ = true;
        return;
    }
    const glm::vec3 offset = (pose_.position - pose_.target) * std::pow(0.9f, steps);
    const float nearest = 1e-3f * scene_size_;
    pose_.position = pose_.target + (glm::length(offset) < nearest ? glm::normalize(offset) * nearest : offset);
    moved_ = true;
}

void CameraControl::fly(glm::vec3 steps) {
    const glm::vec3 forward = glm::normalize(pose_.target - pose_.position);
    const glm::vec3 right = glm::normalize(glm::cross(forward, pose_.up));
    const glm::vec3 up = glm::cross(right, forward);
    const glm::vec3 shift = 0.05f * scene_size_ * (steps.x * right + steps.y * up + steps.z * forward);
    pose_.position += shift;
    pose_.target += shift;
    moved_ = true;
}

void CameraControl::reset() {
    pose_ = start_;
    moved_ = false;
}

void CameraControl::hold(const render::CameraPose& pose) {
    pose_ = pose;
    moved_ = true;
}

void CameraControl::shift(glm::vec3 by) {
    for (render::CameraPose* p : {&pose_, &start_}) {
        p->position += by;
        p->target += by;
    }
}

std::optional<render::CameraPose> CameraControl::pose() const {
    if (!moved_) return std::nullopt;
    return pose_;
}

}  // namespace xilight::view
