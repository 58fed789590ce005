// Internal to the glTF loader: an animation sampled at one time, as the node
// properties it sets (translation, rotation, scale, morph weights).
#pragma once

#include "scene/gltf_context.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <optional>
#include <string>
#include <vector>

namespace xilight::scene::gltf {

// What an animation sets on one node at the sampled time; a property it
// does not animate keeps the node's own value.
struct NodePose {
    std::optional<glm::dvec3> translation, scale;
    std::optional<glm::dquat> rotation;  // unit length
    std::optional<std::vector<double>> weights;
};

// One per node of the file; empty when nothing is posed (every node at rest).
using ScenePose = std::vector<NodePose>;

// The index of the animation `selector` names: its name, else its index
// ("0"); the first one when `selector` is empty. Throws PoseError (scene.hpp)
// when the file has no such animation.
int find_animation(const LoadContext& context, const std::string& selector);

// Animation `animation` at `seconds`, by its samplers' interpolation (STEP,
// LINEAR with rotations slerped, CUBICSPLINE). Before its first key a
// sampler holds the first value, after its last key the last: a time past the
// end does not loop. Throws SceneError for malformed samplers and channels.
ScenePose sample_animation(const LoadContext& context, int animation, double seconds);

}  // namespace xilight::scene::gltf
