#include "render/cascades.hpp"

#include "render/convex_polygon.hpp"
#include "scene/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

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

// Every triangle clipped to the camera's frustum between depths `near` and
// `far`, and `visit` called with each clipped corner in camera view space.
template <typename Visit>
void visible_corners(const scene::Scene& scene, const glm::mat4& camera_view, glm::vec2 tan_half, float near, float far,
                     Visit visit) {
    // In camera view space the camera looks down -z; the depth is -z.
    const glm::vec4 planes[] = {{0, 0, -1, -near}, {0, 0, 1, far},
                                {-1, 0, -tan_half.x, 0}, {1, 0, -tan_half.x, 0},
                                {0, -1, -tan_half.y, 0}, {0, 1, -tan_half.y, 0}};
    for (const auto& prim : scene.primitives) {
        for (std::size_t i = 0; i + 2 < prim.indices.size(); i += 3) {
            ConvexPolygon polygon;
            for (std::size_t c = 0; c < 3; ++c) {
                polygon.corners[polygon.count++] =
                    glm::vec3(camera_view * glm::vec4(prim.vertices[prim.indices[i + c]].position, 1.0f));
            }
            for (const glm::vec4& plane : planes) polygon = clipped(polygon, plane);
            for (int c = 0; c < polygon.count; ++c) visit(polygon.corners[c]);
        }
    }
}

struct CameraFrame {
    glm::mat4 view;
    glm::mat4 to_world;
    glm::vec2 tan_half;
};

CameraFrame camera_frame(const scene::Camera& camera, float aspect) {
    const glm::mat4 view = scene::view_matrix(camera);
    const float tan_y = std::tan(0.5f * camera.yfov);
    return {view, glm::inverse(view), {tan_y * aspect, tan_y}};
}

Rectangle seen_from_light(const scene::Scene& scene, const CameraFrame& camera, const glm::mat4& light_view, float near,
                          float far) {
    Rectangle r;
    const glm::mat4 to_light = light_view * camera.to_world;
    visible_corners(scene, camera.view, camera.tan_half, near, far, [&](glm::vec3 p) {
        const glm::vec2 q = glm::vec2(to_light * glm::vec4(p, 1.0f));
        r.lo = glm::min(r.lo, q);
        r.hi = glm::max(r.hi, q);
    });
    return r;
}

// The nearest and farthest depth at which the camera sees a surface.
std::optional<glm::vec2> visible_depths(const scene::Scene& scene, const scene::Camera& camera, const CameraFrame& frame) {
    float lo = std::numeric_limits<float>::max(), hi = 0.0f;
    visible_corners(scene, frame.view, frame.tan_half, camera.znear, camera.zfar, [&](glm::vec3 p) {
        lo = std::min(lo, -p.z);
        hi = std::max(hi, -p.z);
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
    float near = depths ? depths->x : 0.0f;
    for (std::uint32_t c = 0; c < cascades; ++c) {
        lv.views[c] = whole;  // the whole scene's, where the camera sees nothing in the slice
        if (!depths) continue;
        const float t = static_cast<float>(c + 1) / static_cast<float>(cascades);
        const float far = log_weight * depths->x * std::pow(depths->y / depths->x, t) +
                          (1.0f - log_weight) * (depths->x + (depths->y - depths->x) * t);
        const Rectangle seen = seen_from_light(scene, frame, whole, near, far);
        near = far;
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
