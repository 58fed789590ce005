// Internal to the glTF loader: the node hierarchy flattened into world transforms.
#pragma once

#include "scene/gltf_animation.hpp"
#include "scene/gltf_context.hpp"

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace xilight::scene::gltf {

struct NodeInstance {
    int node = -1;
    // Node space to the file's world space, in double precision: a scene far
    // from its origin keeps its digits until render space subtracts the origin.
    glm::dmat4 world{1.0};
};

// Deeper hierarchies are rejected as malformed.
inline constexpr int max_node_depth = 256;

// The nodes of the scene to load (the default scene, else scene 0, else every
// root node), depth first in file order, each placed by its own transform or
// what `pose` (empty, or one per node) sets of it. Throws for out-of-range
// references, recursive hierarchies, nodes reached twice and malformed transforms.
std::vector<NodeInstance> flatten_scene_nodes(const LoadContext& context, const ScenePose& pose);

// The world transform of every node of `instances`, by node index; nodes
// outside the scene have none.
std::vector<std::optional<glm::dmat4>> node_worlds(const LoadContext& context, const std::vector<NodeInstance>& instances);

}  // namespace xilight::scene::gltf
