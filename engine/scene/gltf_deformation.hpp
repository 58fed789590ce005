// Internal to the glTF loader: a primitive's morph targets blended and its
// skin applied, in glTF's order (morph targets first, then the skin), on the
// CPU at load time: the renderer draws the pose as static geometry.
#pragma once

#include "scene/gltf_animation.hpp"
#include "scene/gltf_context.hpp"
#include "scene/world_primitive.hpp"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace xilight::scene::gltf {

// The morph weights node `node` draws its mesh with: the animation's, else
// the node's, else the mesh's, else zeros; one per morph target (checked).
std::vector<double> morph_weights(const LoadContext& context, int node, const NodePose& animated);

// Adds to each vertex its targets' POSITION, NORMAL and TANGENT
// displacements times their weights. Throws for malformed targets.
void apply_morph_targets(const LoadContext& context, const tinygltf::Primitive& primitive,
                         const std::vector<double>& weights, const std::string& where, LocalTriangles& local);

// Skin `skin`'s joint matrices: each joint's world transform times its
// inverse bind matrix. Throws when a joint is not in the scene or the
// matrices are malformed.
std::vector<glm::dmat4> joint_matrices(const LoadContext& context, int skin,
                                       const std::vector<std::optional<glm::dmat4>>& node_worlds);

// Moves each vertex by the blend of its joints' matrices (JOINTS_n and
// WEIGHTS_n) into the file's world space: the skinned node's own transform
// does not apply, as glTF says, except to a vertex whose weights are all
// zero. Positions end relative to the returned origin, normals and tangents
// in world space; triangles a mirroring blend turns over are rewound.
glm::dvec3 apply_skin(const LoadContext& context, const tinygltf::Primitive& primitive,
                      const std::vector<glm::dmat4>& joints, const glm::dmat4& node_world, const std::string& where,
                      LocalTriangles& local);

}  // namespace xilight::scene::gltf
