#include "scene/gltf_node_objects.hpp"

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace xilight::scene::gltf {

namespace {

constexpr const char* lights_extension = "KHR_lights_punctual";

std::string node_name(const LoadContext& context, const NodeInstance& instance) {
    return describe("node", instance.node, context.model.nodes[std::size_t(instance.node)].name);
}

// Finite and representable where the renderer uses it (single precision).
bool is_finite(double v) { return std::isfinite(v) && std::abs(v) <= std::numeric_limits<float>::max(); }

// The node's -Z axis in world space, unit length.
glm::vec3 node_forward(const LoadContext& context, const NodeInstance& instance) {
    const glm::vec3 forward(glm::dmat3(instance.world) * glm::dvec3(0.0, 0.0, -1.0));
    if (!(glm::length(forward) > 0.0f)) {
        context.fail(node_name(context, instance) + " has a transform that collapses its -Z axis");
    }
    return glm::normalize(forward);
}

glm::vec3 node_position(const NodeInstance& instance, const glm::dvec3& origin) {
    return glm::vec3(glm::dvec3(instance.world[3]) - origin);
}

// KHR_lights_punctual gives a light no size; extras.radius gives a point or
// spot light the radius of the ball it emits from.
float punctual_radius(const LoadContext& context, const std::string& name, const tinygltf::Light& source,
                      LightType type) {
    if (!source.extras.IsObject() || !source.extras.Has("radius")) return 0.0f;
    const tinygltf::Value& radius = source.extras.Get("radius");
    if (!radius.IsNumber() || !(radius.GetNumberAsDouble() >= 0.0 && radius.GetNumberAsDouble() <= max_scene_value)) {
        context.fail(name + ": extras.radius must be a number from 0 to 1e18");
    }
    if (type == LightType::directional) {
        context.warn(name + ": extras.radius is ignored on a directional light");
        return 0.0f;
    }
    return static_cast<float>(radius.GetNumberAsDouble());
}

LightType light_type(const LoadContext& context, const std::string& name, const std::string& type) {
    if (type == "point") return LightType::point;
    if (type == "spot") return LightType::spot;
    if (type == "directional") return LightType::directional;
    context.fail(name + " has unknown type '" + type + "'");
}

}  // namespace

std::optional<Camera> node_camera(const LoadContext& context, const NodeInstance& instance, const glm::dvec3& origin) {
    const int index = context.model.nodes[std::size_t(instance.node)].camera;
    if (index < 0) return std::nullopt;
    if (std::size_t(index) >= context.model.cameras.size()) {
        context.fail(node_name(context, instance) + " refers to camera " + std::to_string(index) +
                     ", but the file has " + std::to_string(context.model.cameras.size()) + " cameras");
    }
    const tinygltf::Camera& source = context.model.cameras[std::size_t(index)];
    const std::string name = describe("camera", index, source.name);
    const bool orthographic = source.type == "orthographic";
    if (!orthographic && source.type != "perspective") context.fail(name + " has unknown type '" + source.type + "'");

    Camera camera;
    if (orthographic) {
        const tinygltf::OrthographicCamera& box = source.orthographic;
        // glTF: xmag and ymag must not be zero; the image's aspect ratio decides the width.
        if (!(box.ymag != 0.0) || !is_finite(box.ymag) || !(std::abs(box.ymag) <= max_scene_value)) {
            context.fail(name + ": ymag must be a non-zero number up to 1e18");
        }
        if (!(box.znear >= 0.0) || !is_finite(box.znear)) context.fail(name + ": znear must be a number >= 0");
        if (!is_finite(box.zfar) || !(box.zfar > box.znear)) {
            context.fail(name + ": zfar must be greater than znear (an orthographic camera needs one)");
        }
        camera.ymag = float(std::abs(box.ymag));
        camera.znear = float(box.znear);
        camera.zfar = float(box.zfar);
    } else {
        const tinygltf::PerspectiveCamera& lens = source.perspective;
        if (!(lens.yfov > 0.0 && lens.yfov < glm::pi<double>())) context.fail(name + ": yfov must be in (0, pi) radians");
        if (!(lens.znear > 0.0) || !is_finite(lens.znear)) context.fail(name + ": znear must be a positive number");
        if (lens.zfar != 0.0 && !is_finite(lens.zfar)) context.fail(name + ": zfar is beyond single precision (3.4e38)");
        if (lens.zfar != 0.0 && !(lens.zfar > lens.znear)) context.fail(name + ": zfar must be greater than znear");
        camera.yfov = float(lens.yfov);
        camera.znear = float(lens.znear);
        camera.zfar = float(lens.zfar);
    }
    camera.position = node_position(instance, origin);
    camera.forward = node_forward(context, instance);
    // Gram-Schmidt: a sheared node transform may tilt +Y off the view plane.
    const glm::vec3 up(glm::dmat3(instance.world) * glm::dvec3(0.0, 1.0, 0.0));
    const glm::vec3 orthogonal_up = up - glm::dot(up, camera.forward) * camera.forward;
    if (!(glm::length(orthogonal_up) > 1e-6f * glm::length(up))) {
        context.fail(node_name(context, instance) + " has a transform that makes its camera's up axis parallel to "
                                                    "its view direction");
    }
    camera.up = glm::normalize(orthogonal_up);
    camera.name = !source.name.empty() ? source.name : context.model.nodes[std::size_t(instance.node)].name;
    return camera;
}

std::optional<Light> node_punctual_light(const LoadContext& context, const NodeInstance& instance,
                                         const glm::dvec3& origin) {
    const tinygltf::Node& node = context.model.nodes[std::size_t(instance.node)];
    const auto found = node.extensions.find(lights_extension);
    if (found == node.extensions.end()) return std::nullopt;
    const tinygltf::Value& reference = found->second;
    if (!reference.IsObject() || !reference.Has("light") || !reference.Get("light").IsInt()) {
        context.fail(node_name(context, instance) + ": " + lights_extension + " must hold an integer 'light'");
    }
    const int index = reference.Get("light").GetNumberAsInt();
    if (index < 0 || std::size_t(index) >= context.model.lights.size()) {
        context.fail(node_name(context, instance) + " refers to light " + std::to_string(index) +
                     ", but the file has " + std::to_string(context.model.lights.size()) + " lights");
    }
    const tinygltf::Light& source = context.model.lights[std::size_t(index)];
    const std::string name = describe("light", index, source.name);

    Light light;
    light.name = source.name;
    light.type = light_type(context, name, source.type);
    glm::dvec3 color(1.0);
    if (!source.color.empty()) {
        if (source.color.size() != 3) context.fail(name + ": color must have 3 components");
        color = glm::dvec3(source.color[0], source.color[1], source.color[2]);
    }
    for (int c = 0; c < 3; ++c) {
        if (!(color[c] >= 0.0 && color[c] <= 1.0)) context.fail(name + ": color is outside [0, 1]");
    }
    if (!(source.intensity >= 0.0 && source.intensity <= max_scene_value)) {
        context.fail(name + ": intensity must be a number from 0 to 1e18");
    }
    if (source.range > 0.0) {
        context.warn(name + ": range is ignored; the light falls off with the inverse square at every distance");
    }
    light.color = glm::vec3(color * source.intensity);
    light.radius = punctual_radius(context, name, source, light.type);
    light.position = node_position(instance, origin);
    light.direction = node_forward(context, instance);
    if (light.type == LightType::spot) {
        const double inner = source.spot.innerConeAngle;
        const double outer = source.spot.outerConeAngle;
        if (!(inner >= 0.0 && inner < outer && outer <= glm::half_pi<double>())) {
            context.fail(name + ": spot cone angles must satisfy 0 <= innerConeAngle < outerConeAngle <= pi/2");
        }
        light.inner_cone = float(inner);
        light.outer_cone = float(outer);
    }
    return light;
}

}  // namespace xilight::scene::gltf
