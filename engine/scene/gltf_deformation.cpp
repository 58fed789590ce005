#include "scene/gltf_deformation.hpp"

#include "scene/gltf_accessor.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace xilight::scene::gltf {

namespace {

std::size_t morph_targets_of(const tinygltf::Model& model, int mesh) {
    const auto& primitives = model.meshes[std::size_t(mesh)].primitives;
    return primitives.empty() ? 0 : primitives.front().targets.size();
}

void check_finite(const LoadContext& context, const std::vector<glm::vec3>& values, const std::string& role) {
    for (std::size_t v = 0; v < values.size(); ++v) {
        if (!std::isfinite(values[v].x) || !std::isfinite(values[v].y) || !std::isfinite(values[v].z)) {
            context.fail(role + ": vertex " + std::to_string(v) + " is not finite");
        }
    }
}

// The cofactor matrix with the determinant's sign: the inverse transpose up to
// a positive factor, defined for singular matrices too.
glm::dmat3 normal_matrix(const glm::dmat3& m) {
    const glm::dmat3 cofactor(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
    return glm::determinant(m) < 0.0 ? -cofactor : cofactor;
}

// JOINTS_n and WEIGHTS_n of one vertex, every set together.
struct Influences {
    std::vector<std::vector<glm::vec4>> joints, weights;  // one per set
};

Influences read_influences(const LoadContext& context, const tinygltf::Primitive& primitive, std::size_t vertices,
                           const std::string& where) {
    Influences influences;
    for (int set = 0;; ++set) {
        const std::string joints_name = "JOINTS_" + std::to_string(set), weights_name = "WEIGHTS_" + std::to_string(set);
        const auto joints = primitive.attributes.find(joints_name);
        const auto weights = primitive.attributes.find(weights_name);
        if (joints == primitive.attributes.end() && weights == primitive.attributes.end()) break;
        if (joints == primitive.attributes.end() || weights == primitive.attributes.end()) {
            context.fail(where + " has " + (joints == primitive.attributes.end() ? weights_name : joints_name) +
                         " without " + (joints == primitive.attributes.end() ? joints_name : weights_name));
        }
        influences.joints.push_back(read_vertex_attribute(context, joints->second, joints_name + " of " + where,
                                                          {TINYGLTF_TYPE_VEC4}, Components::unsigned_integers));
        influences.weights.push_back(read_vertex_attribute(context, weights->second, weights_name + " of " + where,
                                                           {TINYGLTF_TYPE_VEC4}, Components::floats_or_normalized_unsigned));
        for (const auto* values : {&influences.joints.back(), &influences.weights.back()}) {
            if (values->size() != vertices) {
                context.fail(where + " has " + std::to_string(values->size()) + " " +
                             (values == &influences.joints.back() ? joints_name : weights_name) + " values for " +
                             std::to_string(vertices) + " positions");
            }
        }
    }
    return influences;
}

}  // namespace

std::vector<double> morph_weights(const LoadContext& context, int node_index, const NodePose& animated) {
    const tinygltf::Node& node = context.model.nodes[std::size_t(node_index)];
    const std::size_t targets = morph_targets_of(context.model, node.mesh);
    if (targets == 0) return {};  // stray weights of a mesh without targets change nothing
    const tinygltf::Mesh& mesh = context.model.meshes[std::size_t(node.mesh)];
    const std::vector<double> weights = animated.weights ? *animated.weights
                                        : !node.weights.empty() ? node.weights
                                        : !mesh.weights.empty() ? mesh.weights
                                                                : std::vector<double>(targets, 0.0);
    if (weights.size() != targets) {
        const std::string owner = !animated.weights && !node.weights.empty() ? describe("node", node_index, node.name)
                                                                             : describe("mesh", node.mesh, mesh.name);
        context.fail(owner + " has " + std::to_string(weights.size()) + " morph weights for " + std::to_string(targets) +
                     " morph targets");
    }
    for (double w : weights) {
        if (!std::isfinite(w)) context.fail(describe("node", node_index, node.name) + " has a non-finite morph weight");
    }
    return weights;
}

void apply_morph_targets(const LoadContext& context, const tinygltf::Primitive& primitive,
                         const std::vector<double>& weights, const std::string& where, LocalTriangles& local) {
    if (primitive.targets.size() != weights.size()) {
        context.fail(where + " has " + std::to_string(primitive.targets.size()) + " morph targets, where its mesh's "
                     "first primitive has " + std::to_string(weights.size()) + " (glTF wants the same number)");
    }
    const bool quantized = context.quantized();
    for (std::size_t t = 0; t < primitive.targets.size(); ++t) {
        const float weight = float(weights[t]);
        if (weight == 0.0f) continue;
        for (const auto& [name, accessor] : primitive.targets[t]) {
            const bool position = name == "POSITION";
            if (!position && name != "NORMAL" && name != "TANGENT") continue;  // glTF defines only these three
            const std::string role = name + " of " + where + " morph target " + std::to_string(t);
            const Components components = !quantized ? Components::floats
                                          : position ? Components::quantized_position
                                                     : Components::quantized_direction;
            const std::vector<glm::vec3> displacement = read_vec3(context, accessor, role, components);
            if (displacement.size() != local.positions.size()) {
                context.fail(role + " has " + std::to_string(displacement.size()) + " values for " +
                             std::to_string(local.positions.size()) + " positions");
            }
            check_finite(context, displacement, role);
            for (std::size_t v = 0; v < displacement.size(); ++v) {
                if (position) {
                    local.positions[v] += weight * displacement[v];
                } else if (name == "NORMAL" && !local.normals.empty()) {
                    local.normals[v] += weight * displacement[v];
                } else if (name == "TANGENT" && !local.tangents.empty()) {
                    local.tangents[v] += glm::vec4(weight * displacement[v], 0.0f);
                }
            }
        }
    }
    check_finite(context, local.positions, "POSITION of " + where + " once morphed");
}

std::vector<glm::dmat4> joint_matrices(const LoadContext& context, int skin_index,
                                       const std::vector<std::optional<glm::dmat4>>& node_worlds) {
    const auto& model = context.model;
    if (std::size_t(skin_index) >= model.skins.size()) {
        context.fail("a node refers to skin " + std::to_string(skin_index) + ", but the file has " +
                     std::to_string(model.skins.size()) + " skins");
    }
    const tinygltf::Skin& skin = model.skins[std::size_t(skin_index)];
    const std::string name = describe("skin", skin_index, skin.name);
    if (skin.joints.empty()) context.fail(name + " has no joints");
    std::vector<float> inverse_binds;
    if (skin.inverseBindMatrices >= 0) {
        inverse_binds = read_floats(context, skin.inverseBindMatrices, "inverseBindMatrices of " + name,
                                    TINYGLTF_TYPE_MAT4, Components::floats);
        if (inverse_binds.size() < skin.joints.size() * 16) {
            context.fail("inverseBindMatrices of " + name + " holds " + std::to_string(inverse_binds.size() / 16) +
                         " matrices for " + std::to_string(skin.joints.size()) + " joints");
        }
        for (float v : inverse_binds) {
            if (!std::isfinite(v)) context.fail("inverseBindMatrices of " + name + " holds a non-finite value");
        }
    }
    std::vector<glm::dmat4> joints;
    joints.reserve(skin.joints.size());
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        const int node = skin.joints[j];
        if (node < 0 || std::size_t(node) >= node_worlds.size()) {
            context.fail(name + " has joint " + std::to_string(node) + ", but the file has " +
                         std::to_string(node_worlds.size()) + " nodes");
        }
        if (!node_worlds[std::size_t(node)]) {
            context.fail(name + "'s joint " + describe("node", node, model.nodes[std::size_t(node)].name) +
                         " is not in the scene being loaded");
        }
        glm::dmat4 inverse_bind(1.0);
        if (!inverse_binds.empty()) inverse_bind = glm::dmat4(glm::make_mat4(inverse_binds.data() + 16 * j));
        joints.push_back(*node_worlds[std::size_t(node)] * inverse_bind);
    }
    return joints;
}

glm::dvec3 apply_skin(const LoadContext& context, const tinygltf::Primitive& primitive,
                      const std::vector<glm::dmat4>& joints, const glm::dmat4& node_world, const std::string& where,
                      LocalTriangles& local) {
    const std::size_t vertices = local.positions.size();
    const Influences influences = read_influences(context, primitive, vertices, where);
    if (influences.joints.empty()) context.fail(where + " is skinned by its node but has no JOINTS_0 and WEIGHTS_0");

    std::vector<glm::dvec3> positions(vertices);
    std::vector<bool> mirrored(vertices);
    for (std::size_t v = 0; v < vertices; ++v) {
        glm::dmat4 blend(0.0);
        double total = 0.0;
        for (std::size_t set = 0; set < influences.joints.size(); ++set) {
            for (int i = 0; i < 4; ++i) {
                const double weight = influences.weights[set][v][i];
                if (weight == 0.0) continue;
                const auto joint = std::size_t(influences.joints[set][v][i]);
                if (joint >= joints.size()) {
                    context.fail("JOINTS_" + std::to_string(set) + " of " + where + ": vertex " + std::to_string(v) +
                                 " names joint " + std::to_string(joint) + ", but its skin has " +
                                 std::to_string(joints.size()));
                }
                blend += weight * joints[joint];
                total += weight;
            }
        }
        // Weights should sum to 1; exporters' rounding is divided out.
        blend = total > 0.0 ? blend / total : node_world;
        const glm::dmat3 linear(blend);
        positions[v] = glm::dvec3(blend * glm::dvec4(glm::dvec3(local.positions[v]), 1.0));
        mirrored[v] = glm::determinant(linear) < 0.0;
        if (!local.normals.empty()) local.normals[v] = glm::vec3(normal_matrix(linear) * glm::dvec3(local.normals[v]));
        if (!local.tangents.empty()) {
            local.tangents[v] = glm::vec4(glm::vec3(linear * glm::dvec3(local.tangents[v])), local.tangents[v].w);
        }
    }
    // Relative to the middle of the skinned vertices, so that float keeps their detail.
    glm::dvec3 low = positions.front(), high = positions.front();
    for (const glm::dvec3& p : positions) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    const glm::dvec3 origin = 0.5 * (low + high);
    for (std::size_t v = 0; v < vertices; ++v) local.positions[v] = glm::vec3(positions[v] - origin);
    for (std::size_t i = 0; i + 2 < local.indices.size(); i += 3) {
        if (mirrored[local.indices[i]]) std::swap(local.indices[i + 1], local.indices[i + 2]);
    }
    return origin;
}

}  // namespace xilight::scene::gltf
