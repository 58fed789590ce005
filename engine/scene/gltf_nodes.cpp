#include "scene/gltf_nodes.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace xilight::scene::gltf {

namespace {

std::string node_name(const LoadContext& context, int index) {
    return describe("node", index, context.model.nodes[std::size_t(index)].name);
}

void check_finite(const LoadContext& context, int index, const std::vector<double>& values, const char* property) {
    for (double v : values) {
        if (!std::isfinite(v)) context.fail(node_name(context, index) + " has a non-finite " + property);
    }
}

// `animated` overrides the node's own translation, rotation and scale
// (sample_animation refuses to animate a node given by a matrix).
glm::dmat4 local_transform(const LoadContext& context, int index, const NodePose& animated) {
    const tinygltf::Node& node = context.model.nodes[std::size_t(index)];
    // Their lengths were checked on the JSON (gltf_schema.cpp); 1e999 parses as infinity.
    check_finite(context, index, node.matrix, "matrix");
    if (!node.matrix.empty()) {
        glm::dmat4 matrix;
        std::copy(node.matrix.begin(), node.matrix.end(), glm::value_ptr(matrix));  // both column-major
        return matrix;
    }
    check_finite(context, index, node.translation, "translation");
    check_finite(context, index, node.rotation, "rotation");
    check_finite(context, index, node.scale, "scale");

    glm::dmat4 transform(1.0);
    if (animated.translation) {
        transform = glm::translate(transform, *animated.translation);
    } else if (!node.translation.empty()) {
        transform = glm::translate(transform, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (animated.rotation) {
        transform *= glm::mat4_cast(*animated.rotation);
    } else if (!node.rotation.empty()) {
        // glTF stores x, y, z, w; unit length is required, so small drift is renormalised.
        const glm::dquat rotation(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        const double length = glm::length(rotation);
        if (!(length > 0.0)) context.fail(node_name(context, index) + " has a zero-length rotation quaternion");
        transform *= glm::mat4_cast(rotation / length);
    }
    if (animated.scale) {
        transform = glm::scale(transform, *animated.scale);
    } else if (!node.scale.empty()) {
        transform = glm::scale(transform, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    }
    return transform;
}

class HierarchyWalker {
public:
    HierarchyWalker(const LoadContext& context, const ScenePose& pose)
        : context_(context), pose_(pose), state_(context.model.nodes.size(), State::unvisited) {}

    void visit(int index, const glm::dmat4& parent, int depth, std::vector<NodeInstance>& out) {
        const auto& nodes = context_.model.nodes;
        if (depth > max_node_depth) {
            context_.fail("the node hierarchy is deeper than " + std::to_string(max_node_depth) + " levels at " +
                          node_name(context_, index));
        }
        if (state_[std::size_t(index)] == State::on_path) {
            context_.fail(node_name(context_, index) + " is its own ancestor (recursive node hierarchy)");
        }
        if (state_[std::size_t(index)] == State::done) {
            context_.fail(node_name(context_, index) + " is reached twice: it has more than one parent or is listed "
                                                       "twice as a root");
        }
        state_[std::size_t(index)] = State::on_path;
        const NodePose& animated = pose_.empty() ? at_rest : pose_[std::size_t(index)];
        const glm::dmat4 world = parent * local_transform(context_, index, animated);
        out.push_back({index, world});
        for (int child : nodes[std::size_t(index)].children) visit(child, world, depth + 1, out);
        state_[std::size_t(index)] = State::done;
    }

private:
    enum class State { unvisited, on_path, done };
    static inline const NodePose at_rest{};
    const LoadContext& context_;
    const ScenePose& pose_;
    std::vector<State> state_;
};

void check_node_references(const LoadContext& context) {
    const auto& nodes = context.model.nodes;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        for (int child : nodes[i].children) {
            if (child < 0 || std::size_t(child) >= nodes.size()) {
                context.fail(node_name(context, int(i)) + " has child " + std::to_string(child) + ", but the file has " +
                             std::to_string(nodes.size()) + " nodes");
            }
        }
    }
}

std::vector<int> root_nodes(const LoadContext& context) {
    const auto& model = context.model;
    if (model.defaultScene >= 0 || !model.scenes.empty()) {
        const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (std::size_t(scene) >= model.scenes.size()) {
            context.fail("the default scene is " + std::to_string(scene) + ", but the file has " +
                         std::to_string(model.scenes.size()) + " scenes");
        }
        const auto& roots = model.scenes[std::size_t(scene)].nodes;
        for (int root : roots) {
            if (root < 0 || std::size_t(root) >= model.nodes.size()) {
                context.fail(describe("scene", scene, model.scenes[std::size_t(scene)].name) + " lists node " +
                             std::to_string(root) + ", but the file has " + std::to_string(model.nodes.size()) +
                             " nodes");
            }
        }
        return roots;
    }
    std::vector<bool> is_child(model.nodes.size(), false);
    for (const auto& node : model.nodes) {
        for (int child : node.children) is_child[std::size_t(child)] = true;
    }
    std::vector<int> roots;
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
        if (!is_child[i]) roots.push_back(int(i));
    }
    if (roots.empty() && !model.nodes.empty()) {
        context.fail("no scene and no root node: every node is a child of another (recursive node hierarchy)");
    }
    return roots;
}

}  // namespace

std::vector<NodeInstance> flatten_scene_nodes(const LoadContext& context, const ScenePose& pose) {
    check_node_references(context);
    HierarchyWalker walker(context, pose);
    std::vector<NodeInstance> instances;
    for (int root : root_nodes(context)) walker.visit(root, glm::dmat4(1.0), 0, instances);
    return instances;
}

std::vector<std::optional<glm::dmat4>> node_worlds(const LoadContext& context, const std::vector<NodeInstance>& instances) {
    std::vector<std::optional<glm::dmat4>> worlds(context.model.nodes.size());
    for (const NodeInstance& instance : instances) worlds[std::size_t(instance.node)] = instance.world;
    return worlds;
}

}  // namespace xilight::scene::gltf
