#include "render/cascades.hpp"

#include "render/convex_polygon.hpp"
#include "scene/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace xilight::render {
namespace {

// The weight of the logarithmic split against the uniform one (Zhang et al. 2006).
constexpr float log_weight = 0.75f;

// What the camera sees between two depths, as the light sees it: the
// rectangle across the light's axis (in the whole scene's light view) that
// holds every surface the camera sees there, none where it sees nothing.
struct Rectangle {
    glm::vec2 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
    bool empty() const { return lo.x > hi.x; }
};

// The planes "depth >= near" and "depth <= far" in camera view space, which looks down -z.
glm::vec4 nearer_than_depth(float far) { return {0, 0, 1, far}; }
glm::vec4 deeper_than_depth(float near) { return {0, 0, -1, -near}; }

// Every triangle clipped to the camera's frustum between depths `near` and
// `far`, and `visit` called with each clipped polygon in camera view space.
struct CameraFrame {
    glm::mat4 view;
    glm::mat4 to_world;
    std::array<glm::vec4, 4> sides;  // the frustum's side planes in view space, inside where positive
};

CameraFrame camera_frame(const scene::Camera& camera, float aspect) {
    const glm::mat4 view = scene::view_matrix(camera);
    if (camera.orthographic()) {  // a box: |x| <= ymag * aspect, |y| <= ymag
        const float x = camera.ymag * aspect, y = camera.ymag;
        return {view, glm::inverse(view), {{{-1, 0, 0, x}, {1, 0, 0, x}, {0, -1, 0, y}, {0, 1, 0, y}}}};
    }
    const float tan_y = std::tan(0.5f * camera.yfov), tan_x = tan_y * aspect;
    return {view, glm::inverse(view), {{{-1, 0, -tan_x, 0}, {1, 0, -tan_x, 0}, {0, -1, -tan_y, 0}, {0, 1, -tan_y, 0}}}};
}

template <typename Visit>
void visible_polygons(const scene::Scene& scene, const CameraFrame& camera, float near, float far, Visit visit) {
    const glm::vec4 planes[] = {deeper_than_depth(near), nearer_than_depth(far), camera.sides[0], camera.sides[1],
                                camera.sides[2],         camera.sides[3]};
    const glm::mat4& camera_view = camera.view;
    for (const auto& prim : scene.primitives) {
        for (std::size_t t = 0; t < prim.triangle_count(); ++t) {
            ConvexPolygon polygon;
            for (std::size_t c = 0; c < 3; ++c) {
                polygon.corners[polygon.count++] = glm::vec3(camera_view * glm::vec4(prim.corner(t, c).position, 1.0f));
            }
            for (const glm::vec4& plane : planes) polygon = clipped(polygon, plane);
            if (polygon.count > 0) visit(polygon);
        }
    }
}

// For each slice between consecutive `depths`, what the camera sees in it as
// the light sees it. One pass over the scene: each triangle is clipped to the
// whole range once, then to each slice.
std::vector<Rectangle> seen_from_light(const scene::Scene& scene, const CameraFrame& camera, const glm::mat4& light_view,
                                       const std::vector<float>& depths) {
    std::vector<Rectangle> slices(depths.size() - 1);
    const glm::mat4 to_light = light_view * camera.to_world;
    visible_polygons(scene, camera, depths.front(), depths.back(), [&](const ConvexPolygon& seen) {
        for (std::size_t s = 0; s < slices.size(); ++s) {
            const ConvexPolygon part = clipped(clipped(seen, deeper_than_depth(depths[s])), nearer_than_depth(depths[s + 1]));
            for (int c = 0; c < part.count; ++c) {
                const glm::vec2 q = glm::vec2(to_light * glm::vec4(part.corners[c], 1.0f));
                slices[s].lo = glm::min(slices[s].lo, q);
                slices[s].hi = glm::max(slices[s].hi, q);
            }
        }
    });
    return slices;
}

// The nearest and farthest depth at which the camera sees a surface.
std::optional<glm::vec2> visible_depths(const scene::Scene& scene, const scene::Camera& camera, const CameraFrame& frame) {
    float lo = std::numeric_limits<float>::max(), hi = 0.0f;
    visible_polygons(scene, frame, camera.znear, camera.zfar, [&](const ConvexPolygon& seen) {
        for (int c = 0; c < seen.count; ++c) {
            lo = std::min(lo, -seen.corners[c].z);
            hi = std::max(hi, -seen.corners[c].z);
        }
    });
    if (lo > hi) return std::nullopt;
    return glm::vec2(lo, hi);
}

// Half the side of the whole scene's square: its projection maps x and y in [-half, half].
float whole_half(const LightView& view) { return 1.0f / view.proj[0][0]; }

// A cascade's view: the whole scene's moved across the axis to `centre` and
// zoomed so that a square of half side `half` fills the map.
glm::mat4 cascade_view(const glm::mat4& whole, float whole_half, glm::vec2 centre, float half) {
    const float zoom = whole_half / half;
    return glm::scale(glm::mat4(1.0f), glm::vec3(zoom, zoom, 1.0f)) *
           glm::translate(glm::mat4(1.0f), glm::vec3(-centre, 0.0f)) * whole;
}

}  // namespace

LightView cascaded(LightView whole, const scene::Scene& scene, const scene::Camera& camera, float aspect) {
    if (!whole.orthographic || whole.layers() != 1) {
        throw std::invalid_argument("cascaded: expects a directional light's one map over the whole scene");
    }
    if (whole.map_size < 32) return whole;  // halves of a few texels hold nothing
    LightView lv = whole;
    lv.faces = view_cascades + 1;
    lv.views.insert(lv.views.begin(), view_cascades, lv.views.front());
    lv.map_size = std::max(lv.map_size / 2, 1u);
    lv.texel_size = 2.0f * whole_half(lv) / static_cast<float>(lv.map_size);
    fit_cascades(lv, scene, camera, aspect);
    // Worth it where the nearest cascade's texels, at half the map's side,
    // are at least twice as fine as the one map's.
    return layer_zoom(lv, 0) >= 4.0f ? lv : whole;
}

void fit_cascades(LightView& lv, const scene::Scene& scene, const scene::Camera& camera, float aspect) {
    if (!lv.cascaded()) throw std::invalid_argument("fit_cascades: the view has no cascades");
    const glm::mat4& whole = lv.views.back();
    const float half_of_whole = whole_half(lv);
    const CameraFrame frame = camera_frame(camera, aspect);
    const std::optional<glm::vec2> depths = visible_depths(scene, camera, frame);
    const auto cascades = static_cast<std::uint32_t>(lv.layers() - 1);
    for (std::uint32_t c = 0; c < cascades; ++c) lv.views[c] = whole;  // where the camera sees nothing in a slice
    if (!depths) return;
    // An orthographic camera sees as finely far as near: even slices (its nearest depth may be 0).
    const float log_part = camera.orthographic() ? 0.0f : log_weight;
    std::vector<float> splits = {depths->x};
    for (std::uint32_t c = 1; c <= cascades; ++c) {
        const float t = static_cast<float>(c) / static_cast<float>(cascades);
        const float even = depths->x + (depths->y - depths->x) * t;
        splits.push_back(log_part > 0.0f ? log_part * depths->x * std::pow(depths->y / depths->x, t) + (1.0f - log_part) * even
                                         : even);
    }
    const std::vector<Rectangle> slices = seen_from_light(scene, frame, whole, splits);
    for (std::uint32_t c = 0; c < cascades; ++c) {
        const Rectangle& seen = slices[c];
        if (seen.empty()) continue;
        // Square, four texels wider on every side than what it holds: a point
        // is tested in it from two texels inside its border (shadow_layer),
        // and snapping the centre moves it by up to half a texel.
        const float side = std::max(seen.hi.x - seen.lo.x, seen.hi.y - seen.lo.y);
        const float half = std::min(0.5f * side * static_cast<float>(lv.map_size) / static_cast<float>(lv.map_size - 8),
                                    half_of_whole);
        const float texel = 2.0f * half / static_cast<float>(lv.map_size);
        const glm::vec2 centre = glm::round(0.5f * (seen.lo + seen.hi) / texel) * texel;
        if (half > 0.0f) lv.views[c] = cascade_view(whole, half_of_whole, centre, half);
    }
}

}  // namespace xilight::render
