#include "scene/scene_defaults.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace xilight::scene {

namespace {

float bounding_radius(const Bounds& bounds) { return 0.5f * glm::length(bounds.extent()); }

}  // namespace

ViewSide default_view_side(const Bounds& bounds, const std::vector<Primitive>& primitives) {
    const glm::vec3 extent = bounds.extent();
    const float longest = std::max({extent.x, extent.y, extent.z});
    int flat = -1, flat_axes = 0;
    for (int axis = 0; axis < 3; ++axis) {
        if (extent[axis] < 0.1f * longest) {
            flat = axis;
            ++flat_axes;
        }
    }
    if (flat_axes == 1) {
        double facing = 0.0;  // twice the area-weighted normal's component along the flat axis
        for (const Primitive& p : primitives) {
            for (std::size_t t = 0; t < p.triangle_count(); ++t) {
                const glm::vec3 a = p.corner(t, 0).position, b = p.corner(t, 1).position, c = p.corner(t, 2).position;
                facing += double(glm::cross(b - a, c - a)[flat]);
            }
        }
        const float sign = facing >= 0.0 ? 1.0f : -1.0f;
        glm::vec3 towards(0.0f);
        towards[flat] = sign;
        const glm::vec3 up = flat == 1 ? glm::vec3(0.0f, 0.0f, -sign) : glm::vec3(0.0f, 1.0f, 0.0f);
        return {towards, up};
    }
    const float up = glm::radians(30.0f), around = glm::radians(45.0f);
    return {{std::cos(up) * std::sin(around), std::sin(up), std::cos(up) * std::cos(around)}, {0.0f, 1.0f, 0.0f}};
}

namespace {

// Points `camera` along `forward` with `up` made orthogonal to it; returns its right.
glm::vec3 aim(Camera& camera, glm::vec3 forward, glm::vec3 up) {
    camera.forward = glm::normalize(forward);
    camera.up = glm::normalize(glm::cross(glm::cross(camera.forward, up), camera.forward));
    return glm::cross(camera.forward, camera.up);
}

glm::vec3 box_corner(const Bounds& bounds, int c) {
    const glm::vec3 half = 0.5f * bounds.extent();
    return {(c & 1) ? half.x : -half.x, (c & 2) ? half.y : -half.y, (c & 4) ? half.z : -half.z};
}

}  // namespace

Camera framing_camera(const Bounds& bounds, glm::vec3 forward, glm::vec3 up, float yfov, float aspect) {
    Camera camera;
    camera.yfov = yfov;
    const glm::vec3 right = aim(camera, forward, up);
    // The tangents of the half fields of view less the margin.
    const float fill = 1.0f - framing_margin;
    const float tan_y = std::tan(0.5f * yfov) * fill, tan_x = std::tan(0.5f * yfov) * aspect * fill;
    // The nearest distance from the centre at which each corner of the box
    // projects inside both: a corner at (x, y) across the view and f along it
    // needs distance + f >= |x| / tan_x and >= |y| / tan_y. The box's
    // corners bound every vertex, and fitting them (not the bounding sphere)
    // fills the image without touching its edges.
    const glm::vec3 center = bounds.center();
    const float radius = std::max(bounding_radius(bounds), 1e-6f);
    float distance = 0.0f, nearest_along = 0.0f;
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 corner = box_corner(bounds, c);
        const float across_x = std::abs(glm::dot(corner, right)), across_y = std::abs(glm::dot(corner, camera.up));
        const float along = glm::dot(corner, camera.forward);
        distance = std::max({distance, across_x / tan_x - along, across_y / tan_y - along});
        nearest_along = std::min(nearest_along, along);
    }
    // The whole box in front of the camera, even a corner on the view axis.
    distance = std::max(distance, 0.05f * radius - nearest_along);
    const float nearest = distance + nearest_along;
    camera.position = center - distance * camera.forward;
    // The box lies between `nearest` and distance + radius; leave margins both ways.
    camera.znear = 0.5f * nearest;
    camera.zfar = distance + 2.0f * radius;
    return camera;
}

Camera framing_orthographic_camera(const Bounds& bounds, glm::vec3 forward, glm::vec3 up, float aspect) {
    Camera camera;
    const glm::vec3 right = aim(camera, forward, up);
    float half_height = 0.0f;
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 corner = box_corner(bounds, c);
        half_height = std::max({half_height, std::abs(glm::dot(corner, camera.up)), std::abs(glm::dot(corner, right)) / aspect});
    }
    const float radius = std::max(bounding_radius(bounds), 1e-6f);
    camera.ymag = std::max(half_height, 1e-6f * radius) / (1.0f - framing_margin);
    // Any distance sees the same image: two radii keep the whole box between the planes.
    camera.position = bounds.center() - 2.0f * radius * camera.forward;
    camera.znear = 0.5f * radius;
    camera.zfar = 4.0f * radius;
    return camera;
}

Camera default_camera(const Bounds& bounds, const std::vector<Primitive>& primitives) {
    const ViewSide side = default_view_side(bounds, primitives);
    Camera camera = framing_camera(bounds, -side.towards_camera, side.up, glm::radians(45.0f), 1.0f);
    camera.is_default = true;
    return camera;
}

Light default_sun(const Camera& camera) {
    // glTF's up is +Y; "behind the camera" is its view direction's horizontal part.
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    glm::vec3 back = -camera.forward - glm::dot(-camera.forward, up) * up;
    if (glm::length(back) < 1e-3f) back = camera.up - glm::dot(camera.up, up) * up;  // looking straight down or up
    back = glm::normalize(back);
    const glm::vec3 right = glm::cross(-back, up);
    const float elevation = glm::radians(50.0f), around = glm::radians(15.0f);
    const glm::vec3 towards_sun =
        std::cos(elevation) * (std::cos(around) * back + std::sin(around) * right) + std::sin(elevation) * up;
    Light light;
    light.name = "default sun";
    light.type = LightType::directional;
    light.direction = -glm::normalize(towards_sun);
    light.color = glm::vec3(2.0f);
    light.is_default = true;
    return light;
}

glm::vec3 default_sky_radiance() { return glm::vec3(0.25f); }

float far_plane_for_bounds(const glm::vec3& position, float znear, const Bounds& bounds) {
    float farthest = 0.0f;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 point((corner & 1) ? bounds.max.x : bounds.min.x, (corner & 2) ? bounds.max.y : bounds.min.y,
                              (corner & 4) ? bounds.max.z : bounds.min.z);
        farthest = std::max(farthest, glm::length(point - position));
    }
    return std::max(1.1f * farthest, 2.0f * znear);
}

}  // namespace xilight::scene
