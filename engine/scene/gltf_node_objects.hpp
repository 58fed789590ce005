// Internal to the glTF loader: the camera and the punctual light a node carries.
#pragma once

#include "scene/gltf_context.hpp"
#include "scene/gltf_nodes.hpp"
#include "scene/scene.hpp"

#include <optional>

namespace xilight::scene::gltf {

// The node's camera, perspective or orthographic, placed by the node's world
// transform: it looks down the node's -Z with +Y up. A perspective camera's
// zfar is 0 when the file gives none (an infinite projection in glTF); the
// caller derives one from the bounds. Positions are in render space: world
// space less `origin`.
std::optional<Camera> node_camera(const LoadContext& context, const NodeInstance& instance, const glm::dvec3& origin);

// The node's KHR_lights_punctual light: position from the node, direction its
// -Z, color * intensity as Light::color. Range is not used.
std::optional<Light> node_punctual_light(const LoadContext& context, const NodeInstance& instance,
                                         const glm::dvec3& origin);

}  // namespace xilight::scene::gltf
