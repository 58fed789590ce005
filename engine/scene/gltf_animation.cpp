#include "scene/gltf_animation.hpp"

#include "scene/gltf_accessor.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

namespace xilight::scene::gltf {

namespace {

enum class Interpolation { step, linear, cubic_spline };

enum class Path { translation, rotation, scale, weights };

// A sampler's keys: `times` increasing, and per key `width` values, three
// groups of them (in-tangent, value, out-tangent) for a cubic spline.
struct Keys {
    std::vector<float> times;
    std::vector<float> values;
    std::size_t width = 0;
    Interpolation interpolation = Interpolation::linear;

    // Group g (0 in-tangent, 1 value, 2 out-tangent; 0 for step and linear) of key k.
    const float* at(std::size_t k, std::size_t g) const {
        const std::size_t groups = interpolation == Interpolation::cubic_spline ? 3 : 1;
        return values.data() + (k * groups + (groups == 3 ? g : 0)) * width;
    }
};

std::optional<Path> path_of(std::string_view name) {
    if (name == "translation") return Path::translation;
    if (name == "rotation") return Path::rotation;
    if (name == "scale") return Path::scale;
    if (name == "weights") return Path::weights;
    return std::nullopt;
}

// The morph targets of a node's mesh: the number of weights an animation of it gives per key.
std::size_t morph_targets_of(const tinygltf::Model& model, const tinygltf::Node& node) {
    if (node.mesh < 0 || std::size_t(node.mesh) >= model.meshes.size()) return 0;
    const auto& primitives = model.meshes[std::size_t(node.mesh)].primitives;
    return primitives.empty() ? 0 : primitives.front().targets.size();
}

Keys read_keys(const LoadContext& context, const tinygltf::AnimationSampler& sampler, Path path, std::size_t width,
               const std::string& where) {
    Keys keys;
    keys.width = width;
    if (sampler.interpolation == "STEP") {
        keys.interpolation = Interpolation::step;
    } else if (sampler.interpolation == "CUBICSPLINE") {
        keys.interpolation = Interpolation::cubic_spline;
    } else if (sampler.interpolation.empty() || sampler.interpolation == "LINEAR") {
        keys.interpolation = Interpolation::linear;
    } else {
        context.fail(where + " has interpolation '" + sampler.interpolation +
                     "'; glTF defines LINEAR, STEP and CUBICSPLINE");
    }
    keys.times = read_floats(context, sampler.input, "input of " + where, TINYGLTF_TYPE_SCALAR, Components::floats);
    for (std::size_t k = 0; k < keys.times.size(); ++k) {
        if (!std::isfinite(keys.times[k]) || (k > 0 && !(keys.times[k] > keys.times[k - 1]))) {
            context.fail("input of " + where + ": key " + std::to_string(k) +
                         " is not a finite time later than the one before (key times must increase)");
        }
    }
    const bool vectors = path != Path::weights;
    const Components components =
        path == Path::rotation || path == Path::weights ? Components::floats_or_normalized : Components::floats;
    const int type = path == Path::rotation ? TINYGLTF_TYPE_VEC4 : vectors ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_SCALAR;
    keys.values = read_floats(context, sampler.output, "output of " + where, type, components);
    const std::size_t groups = keys.interpolation == Interpolation::cubic_spline ? 3 : 1;
    if (keys.values.size() != keys.times.size() * groups * width) {
        context.fail("output of " + where + " has " + std::to_string(keys.values.size()) + " values for " +
                     std::to_string(keys.times.size()) + " keys; " + sampler.interpolation + " needs " +
                     std::to_string(groups * width) + " per key");
    }
    for (float v : keys.values) {
        if (!std::isfinite(v)) context.fail("output of " + where + " holds a non-finite value");
    }
    return keys;
}

std::vector<double> values_of(const float* first, std::size_t width) { return std::vector<double>(first, first + width); }

// The keys' value at `seconds`, `width` numbers (a quaternion's x, y, z, w
// for rotations, normalized by the caller).
std::vector<double> sample(const Keys& keys, double seconds, bool rotation) {
    const std::size_t last = keys.times.size() - 1;
    if (!(seconds > keys.times.front())) return values_of(keys.at(0, 1), keys.width);
    if (seconds >= keys.times[last]) return values_of(keys.at(last, 1), keys.width);
    // times[k] <= seconds < times[k + 1], compared in double.
    const auto after = std::upper_bound(keys.times.begin(), keys.times.end(), seconds,
                                        [](double s, float t) { return s < double(t); });
    const std::size_t k = std::size_t(after - keys.times.begin()) - 1;
    const double t0 = keys.times[k], t1 = keys.times[k + 1], delta = t1 - t0;
    const double s = std::clamp((seconds - t0) / delta, 0.0, 1.0);
    const float* a = keys.at(k, 1);
    const float* b = keys.at(k + 1, 1);
    std::vector<double> out(keys.width);
    switch (keys.interpolation) {
        case Interpolation::step: return values_of(a, keys.width);
        case Interpolation::linear:
            if (rotation) {
                // glm's slerp takes the shorter arc, as glTF asks.
                const glm::dquat qa(a[3], a[0], a[1], a[2]), qb(b[3], b[0], b[1], b[2]);
                const glm::dquat q = glm::slerp(glm::normalize(qa), glm::normalize(qb), s);
                return {q.x, q.y, q.z, q.w};
            }
            for (std::size_t c = 0; c < keys.width; ++c) out[c] = double(a[c]) + s * (double(b[c]) - double(a[c]));
            return out;
        case Interpolation::cubic_spline: {
            // Hermite with tangents scaled by the key interval (glTF 2.0, Appendix C).
            const float* out_tangent = keys.at(k, 2);
            const float* in_tangent = keys.at(k + 1, 0);
            const double s2 = s * s, s3 = s2 * s;
            for (std::size_t c = 0; c < keys.width; ++c) {
                out[c] = (2 * s3 - 3 * s2 + 1) * a[c] + (s3 - 2 * s2 + s) * delta * out_tangent[c] +
                         (-2 * s3 + 3 * s2) * b[c] + (s3 - s2) * delta * in_tangent[c];
            }
            return out;
        }
    }
    return out;
}

}  // namespace

int find_animation(const LoadContext& context, const std::string& selector) {
    const auto& animations = context.model.animations;
    if (animations.empty()) throw PoseError("no animation '" + selector + "' to pose: the file has no animations");
    if (selector.empty()) return 0;
    for (std::size_t i = 0; i < animations.size(); ++i) {
        if (animations[i].name == selector) return int(i);
    }
    if (selector.size() < 9 && selector.find_first_not_of("0123456789") == std::string::npos) {
        const std::size_t index = std::stoul(selector);
        if (index < animations.size()) return int(index);
    }
    std::string known;
    for (std::size_t i = 0; i < animations.size() && i < 8; ++i) {
        known += (i ? ", " : "") + describe("animation", int(i), animations[i].name);
    }
    if (animations.size() > 8) known += ", ...";
    throw PoseError("no animation '" + selector + "' to pose (the file has " + std::to_string(animations.size()) +
                    ": " + known + ")");
}

ScenePose sample_animation(const LoadContext& context, int index, double seconds) {
    const tinygltf::Model& model = context.model;
    const tinygltf::Animation& animation = model.animations[std::size_t(index)];
    const std::string name = describe("animation", index, animation.name);
    ScenePose pose(model.nodes.size());
    for (std::size_t c = 0; c < animation.channels.size(); ++c) {
        const tinygltf::AnimationChannel& channel = animation.channels[c];
        const std::string where = name + " channel " + std::to_string(c);
        // A channel without a node targets something an extension defines (KHR_animation_pointer).
        if (channel.target_node < 0) continue;
        if (std::size_t(channel.target_node) >= model.nodes.size()) {
            context.fail(where + " targets node " + std::to_string(channel.target_node) + ", but the file has " +
                         std::to_string(model.nodes.size()) + " nodes");
        }
        const std::optional<Path> path = path_of(channel.target_path);
        if (!path) {
            context.fail(where + " animates '" + channel.target_path +
                         "'; glTF defines translation, rotation, scale and weights");
        }
        if (channel.sampler < 0 || std::size_t(channel.sampler) >= animation.samplers.size()) {
            context.fail(where + " refers to sampler " + std::to_string(channel.sampler) + ", but the animation has " +
                         std::to_string(animation.samplers.size()));
        }
        const tinygltf::Node& node = model.nodes[std::size_t(channel.target_node)];
        const std::string node_name = describe("node", channel.target_node, node.name);
        if (!node.matrix.empty() && *path != Path::weights) {
            context.fail(where + " animates the " + channel.target_path + " of " + node_name +
                         ", which has a matrix (glTF animates only nodes given by translation, rotation and scale)");
        }
        const std::size_t targets = morph_targets_of(model, node);
        if (*path == Path::weights && targets == 0) {
            context.fail(where + " animates the morph weights of " + node_name + ", whose mesh has no morph targets");
        }
        const std::size_t width = *path == Path::rotation ? 4 : *path == Path::weights ? targets : 3;
        const Keys keys = read_keys(context, animation.samplers[std::size_t(channel.sampler)], *path, width,
                                    where + " (sampler " + std::to_string(channel.sampler) + ")");
        const std::vector<double> v = sample(keys, seconds, *path == Path::rotation);
        NodePose& target = pose[std::size_t(channel.target_node)];
        switch (*path) {
            case Path::translation: target.translation = glm::dvec3(v[0], v[1], v[2]); break;
            case Path::scale: target.scale = glm::dvec3(v[0], v[1], v[2]); break;
            case Path::rotation: {
                const glm::dquat q(v[3], v[0], v[1], v[2]);
                if (!(glm::length(q) > 0.0)) context.fail(where + " gives a zero-length rotation at this time");
                target.rotation = glm::normalize(q);
                break;
            }
            case Path::weights: target.weights = v; break;
        }
    }
    return pose;
}

}  // namespace xilight::scene::gltf
