#include "render/light_view.hpp"

#include "render/convex_polygon.hpp"
#include "render/light_coverage.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace xilight::render {

glm::vec3 light_axis(const scene::Scene& scene, const scene::Light& light) {
    if (light.type != scene::LightType::point) return glm::normalize(light.direction);
    const glm::vec3 to_center = scene.bounds.center() - light.position;
    return glm::length(to_center) > 0.0f ? glm::normalize(to_center) : glm::vec3(0.0f, -1.0f, 0.0f);
}

namespace {

glm::vec3 up_for(glm::vec3 axis) {
    return std::abs(axis.y) < 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
}

// Vulkan's framebuffer y points down; GLM's projections assume up.
glm::mat4 flip_y(glm::mat4 proj) {
    proj[1][1] = -proj[1][1];
    return proj;
}

// Reversed depth: GLM's projections with near and far swapped map near to 1
// and far to 0. Float depth is densest near 0, which then holds the far end,
// where 1 - near/z would otherwise round away (docs/robustness.md).
glm::mat4 reversed_perspective(float tan_half, float near, float far) {
    return flip_y(glm::perspectiveRH_ZO(2.0f * std::atan(tan_half), 1.0f, far, near));
}

glm::mat4 reversed_orthographic(float half, float near, float far) {
    return flip_y(glm::orthoRH_ZO(-half, half, -half, half, far, near));
}

// The smallest depth of any surface inside the pyramid |x|, |y| <= tan_half * z
// seen through `view`, deeper than min_depth and on the positive side of
// every plane of `also` (in the same x, y, depth coordinates). Surfaces reach
// it between their vertices (a wall passing beside a light inside a box), so
// each triangle is clipped to the pyramid rather than its vertices tested.
float nearest_surface_depth(const scene::Scene& scene, const glm::mat4& view, float tan_half, float min_depth,
                            const std::vector<glm::vec4>& also, float none) {
    std::vector<glm::vec4> planes = {{0.0f, 0.0f, 1.0f, -min_depth}, {-1.0f, 0.0f, tan_half, 0.0f},
                                     {1.0f, 0.0f, tan_half, 0.0f},   {0.0f, -1.0f, tan_half, 0.0f},
                                     {0.0f, 1.0f, tan_half, 0.0f}};
    planes.insert(planes.end(), also.begin(), also.end());
    float nearest = none;
    for (const auto& prim : scene.primitives) {
        for (std::size_t t = 0; t < prim.triangle_count(); ++t) {
            ConvexPolygon polygon;  // in light view space: x and y across the axis, z the depth along it
            for (std::size_t c = 0; c < 3; ++c) {
                const glm::vec3 p = glm::vec3(view * glm::vec4(prim.corner(t, c).position, 1.0f));
                polygon.corners[polygon.count++] = glm::vec3(p.x, p.y, -p.z);
            }
            for (const glm::vec4& plane : planes) polygon = clipped(polygon, plane);
            for (int c = 0; c < polygon.count; ++c) nearest = std::min(nearest, polygon.corners[c].z);
        }
    }
    return nearest;
}

// Each cube face as a rotation of the light's own view space (which looks
// along its axis): where the face looks and which way is up in it.
glm::mat4 face_rotation(CubeFace face) {
    const glm::vec3 zero(0.0f);
    switch (face) {
    case CubeFace::front: return glm::mat4(1.0f);
    case CubeFace::right: return glm::lookAtRH(zero, glm::vec3(1, 0, 0), glm::vec3(0, 1, 0));
    case CubeFace::left: return glm::lookAtRH(zero, glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0));
    case CubeFace::up: return glm::lookAtRH(zero, glm::vec3(0, 1, 0), glm::vec3(0, 0, 1));
    case CubeFace::down: return glm::lookAtRH(zero, glm::vec3(0, -1, 0), glm::vec3(0, 0, -1));
    case CubeFace::back: return glm::lookAtRH(zero, glm::vec3(0, 0, 1), glm::vec3(0, 1, 0));
    }
    return glm::mat4(1.0f);
}

// The plane "in front of the light by more than `coplanar`" in the x, y,
// depth coordinates of a face whose view is face_rotation * (the light's view).
glm::vec4 in_front_plane(const glm::mat4& rotation, float coplanar) {
    // In the light's view space the plane is -z - coplanar >= 0; a point of the
    // face's view space is rotation^T times it there.
    const glm::vec3 n = glm::vec3(glm::transpose(rotation) * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f));
    return {n.x, n.y, -n.z, -coplanar};  // depth is -z in the face's coordinates
}

LightView directional_view(const scene::Scene& scene, glm::vec3 axis, float scene_size, std::uint32_t map_size) {
    LightView lv;
    const glm::vec3 eye = scene.bounds.center() - axis * scene_size;
    const glm::mat4 view = glm::lookAtRH(eye, eye + axis, up_for(axis));
    float half = 0.0f, z_min = std::numeric_limits<float>::max(), z_max = 0.0f;
    for (const auto& prim : scene.primitives) {
        for (const auto& v : prim.vertices) {
            const glm::vec3 p = glm::vec3(view * glm::vec4(v.position, 1.0f));
            half = std::max({half, std::abs(p.x), std::abs(p.y)});
            z_min = std::min(z_min, -p.z);
            z_max = std::max(z_max, -p.z);
        }
    }
    half *= 1.01f;
    const float margin = 0.01f * (z_max - z_min) + 1e-6f * scene_size;
    lv.views = {view};
    lv.eyes = {eye};
    lv.near = std::max(z_min - margin, 0.0f);
    lv.far = z_max + margin;
    lv.orthographic = true;
    lv.proj = reversed_orthographic(half, lv.near, lv.far);
    lv.map_size = map_size;
    lv.texel_size = 2.0f * half / static_cast<float>(map_size);
    return lv;
}

}  // namespace

LightView fit_light_view(const scene::Scene& scene, const scene::Light& light, std::uint32_t map_size) {
    const glm::vec3 eye = light.position;
    return fit_light_view(scene, light, map_size, std::span(&eye, 1));
}

LightView fit_light_view(const scene::Scene& scene, const scene::Light& light, std::uint32_t map_size,
                         std::span<const glm::vec3> eyes) {
    SceneOccluders occluders(scene);
    return fit_light_view(occluders, light, map_size, eyes);
}

LightView fit_light_view(SceneOccluders& occluders, const scene::Light& light, std::uint32_t map_size,
                         std::span<const glm::vec3> eyes) {
    const scene::Scene& scene = occluders.scene();
    if (eyes.empty()) throw std::invalid_argument("fit_light_view: no eye to look from");
    const glm::vec3 axis = light_axis(scene, light);
    const float scene_size = std::max(glm::length(scene.bounds.extent()), 1e-30f);
    if (light.type == scene::LightType::directional) return directional_view(scene, axis, scene_size, map_size);

    // Every eye looks along the light's axis; the layout (one map or a cube)
    // and the projection are one for all, wide and deep enough for each.
    std::vector<glm::mat4> views;
    for (const glm::vec3& eye : eyes) views.push_back(glm::lookAtRH(eye, eye + axis, up_for(axis)));
    float z_max = 0.0f, reach = 0.0f;
    for (const glm::vec3& eye : eyes) {
        for (const auto& prim : scene.primitives) {
            for (const auto& v : prim.vertices) {
                z_max = std::max(z_max, glm::dot(v.position - eye, axis));
                reach = std::max(reach, glm::distance(v.position, eye));
            }
        }
    }
    if (z_max <= 0.0f) z_max = scene_size;  // nothing in front of the light: any frustum will do
    // Surfaces within 1e-5 of the depth range of the light count as coplanar
    // with it (the Cornell box's ceiling around its emitter, which float
    // rounding puts about 1e-7 off) and are left out. Anything deeper is kept:
    // far/near may then reach 2e5, which the reversed depth resolves.
    const float coplanar = 1e-5f * z_max;
    // Every vertex in front of the light: then every occluder in front of it
    // (its projection is its vertices' hull) casts its whole shadow inside.
    const float widest = std::tan(glm::radians(80.0f));
    const float cone = light.type == scene::LightType::spot ? std::tan(std::min(light.outer_cone, 1.5f)) : widest;
    float tan_half = std::tan(glm::radians(1.0f));
    for (const glm::mat4& view : views) {
        for (const auto& prim : scene.primitives) {
            for (const auto& v : prim.vertices) {
                const glm::vec3 p = glm::vec3(view * glm::vec4(v.position, 1.0f));
                const float z = -p.z;
                if (z > coplanar) tan_half = std::max({tan_half, std::abs(p.x) / z, std::abs(p.y) / z});
            }
        }
    }
    tan_half = std::min({tan_half * 1.01f, widest, cone});
    const glm::mat4 light_view = glm::lookAtRH(light.position, light.position + axis, up_for(axis));
    LightView lv;
    lv.eyes.assign(eyes.begin(), eyes.end());
    if (!shadows_outside_frustum(occluders, light, light_view, tan_half, coplanar)) {
        float nearest = z_max;
        for (const glm::mat4& view : views) nearest = std::min(nearest, nearest_surface_depth(scene, view, tan_half, coplanar, {}, z_max));
        lv.views = views;
        lv.near = 0.5f * nearest;
        lv.far = 1.01f * z_max;
        lv.proj = reversed_perspective(tan_half, lv.near, lv.far);
        lv.map_size = map_size;
        lv.texel_size = 2.0f * tan_half / static_cast<float>(map_size);
        return lv;
    }
    lv.faces = light.type == scene::LightType::point ? 6 : 5;
    float nearest = reach;
    for (const glm::mat4& view : views) {
        for (std::uint32_t f = 0; f < lv.faces; ++f) {
            const glm::mat4 rotation = face_rotation(static_cast<CubeFace>(f));
            lv.views.push_back(rotation * view);
            // An area or spot light lights only what lies in front of it.
            std::vector<glm::vec4> also;
            if (light.type != scene::LightType::point) also.push_back(in_front_plane(rotation, coplanar));
            nearest = std::min(nearest, nearest_surface_depth(scene, lv.views.back(), 1.0f, coplanar, also, reach));
        }
    }
    lv.near = 0.5f * nearest;
    lv.far = 1.01f * reach;
    lv.proj = reversed_perspective(1.0f, lv.near, lv.far);
    lv.map_size = std::max(map_size / 2, 1u);
    lv.texel_size = 2.0f / static_cast<float>(lv.map_size);
    return lv;
}

std::optional<std::uint32_t> shadow_layer(const LightView& lv, glm::vec3 p) {
    if (!lv.has_maps()) return std::nullopt;
    const glm::vec3 v = glm::vec3(lv.views.front() * glm::vec4(p, 1.0f));
    std::uint32_t layer = 0;
    if (lv.cascaded()) {
        const float inside = 1.0f - 4.0f / static_cast<float>(lv.map_size);  // two texels from the border, in clip units
        layer = lv.layers() - 1;
        for (std::uint32_t c = 0; c + 1 < lv.layers(); ++c) {
            const glm::vec4 clip = lv.proj * lv.views[c] * glm::vec4(p, 1.0f);
            if (std::max(std::abs(clip.x), std::abs(clip.y)) <= inside * clip.w) {
                layer = c;
                break;
            }
        }
    } else if (lv.cube()) {
        const float x = std::abs(v.x), y = std::abs(v.y);
        CubeFace face = CubeFace::front;
        if (-v.z >= x && -v.z >= y) face = CubeFace::front;
        else if (v.z >= x && v.z >= y) face = CubeFace::back;
        else if (x >= y) face = v.x > 0.0f ? CubeFace::right : CubeFace::left;
        else face = v.y > 0.0f ? CubeFace::up : CubeFace::down;
        layer = static_cast<std::uint32_t>(face);
        if (layer >= lv.layers()) return std::nullopt;
    }
    const glm::vec4 clip = lv.proj * lv.views[layer] * glm::vec4(p, 1.0f);
    const float z = -(lv.views[layer] * glm::vec4(p, 1.0f)).z;
    if (z < lv.near || z > lv.far) return std::nullopt;
    if (!lv.cube() && (std::abs(clip.x) > clip.w || std::abs(clip.y) > clip.w)) return std::nullopt;
    return layer;
}

float layer_zoom(const LightView& lv, std::uint32_t layer) {
    if (!lv.cascaded()) return 1.0f;
    const glm::mat4& v = lv.views.at(layer);
    return glm::length(glm::vec3(v[0][0], v[1][0], v[2][0]));  // the length of its first row
}

float world_texel_size(const LightView& lv, glm::vec3 p) {
    const std::uint32_t layer = shadow_layer(lv, p).value_or(0);
    if (lv.orthographic) return lv.texel_size / layer_zoom(lv, layer);
    return lv.texel_size * -(lv.views[layer] * glm::vec4(p, 1.0f)).z;
}

}  // namespace xilight::render
