#include "render/light_view.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace xilight::render {
namespace {

glm::vec3 light_axis(const scene::Scene& scene, const scene::Light& light) {
    if (light.type != scene::LightType::point) return glm::normalize(light.direction);
    const glm::vec3 to_center = scene.bounds.center() - light.position;
    return glm::length(to_center) > 0.0f ? glm::normalize(to_center) : glm::vec3(0.0f, -1.0f, 0.0f);
}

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

// A convex polygon in light view space, x and y across the axis, z the depth
// along it (at most 3 + 5 corners once clipped by five planes).
struct Polygon {
    std::array<glm::vec3, 8> corners;
    int count = 0;
};

// Keeps the part where dot(plane, (x, y, z, 1)) >= 0 (Sutherland-Hodgman).
Polygon clipped(const Polygon& in, glm::vec4 plane) {
    Polygon out;
    for (int i = 0; i < in.count; ++i) {
        const glm::vec3 a = in.corners[i], b = in.corners[(i + 1) % in.count];
        const float da = glm::dot(plane, glm::vec4(a, 1.0f)), db = glm::dot(plane, glm::vec4(b, 1.0f));
        if (da >= 0.0f) out.corners[out.count++] = a;
        if ((da >= 0.0f) != (db >= 0.0f)) out.corners[out.count++] = a + (b - a) * (da / (da - db));
    }
    return out;
}

// The smallest depth of any surface inside the pyramid |x|, |y| <= tan_half * z
// and deeper than min_depth. Surfaces reach it between their vertices (a wall
// passing beside a light inside a box), so each triangle is clipped to the
// pyramid rather than its vertices tested.
float nearest_surface_depth(const scene::Scene& scene, const glm::mat4& view, float tan_half, float min_depth,
                            float none) {
    const glm::vec4 planes[] = {{0.0f, 0.0f, 1.0f, -min_depth},  {-1.0f, 0.0f, tan_half, 0.0f},
                                {1.0f, 0.0f, tan_half, 0.0f}, {0.0f, -1.0f, tan_half, 0.0f},
                                {0.0f, 1.0f, tan_half, 0.0f}};
    float nearest = none;
    for (const auto& prim : scene.primitives) {
        for (std::size_t i = 0; i + 2 < prim.indices.size(); i += 3) {
            Polygon polygon;
            for (std::size_t c = 0; c < 3; ++c) {
                const glm::vec3 p = glm::vec3(view * glm::vec4(prim.vertices[prim.indices[i + c]].position, 1.0f));
                polygon.corners[polygon.count++] = glm::vec3(p.x, p.y, -p.z);
            }
            for (const glm::vec4& plane : planes) polygon = clipped(polygon, plane);
            for (int c = 0; c < polygon.count; ++c) nearest = std::min(nearest, polygon.corners[c].z);
        }
    }
    return nearest;
}

}  // namespace

LightView fit_light_view(const scene::Scene& scene, const scene::Light& light, std::uint32_t map_size) {
    const glm::vec3 axis = light_axis(scene, light);
    const float scene_size = std::max(glm::length(scene.bounds.extent()), 1e-30f);
    LightView lv;
    if (light.type == scene::LightType::directional) {
        const glm::vec3 eye = scene.bounds.center() - axis * scene_size;
        lv.view = glm::lookAtRH(eye, eye + axis, up_for(axis));
        float half = 0.0f, z_min = std::numeric_limits<float>::max(), z_max = 0.0f;
        for (const auto& prim : scene.primitives) {
            for (const auto& v : prim.vertices) {
                const glm::vec3 p = glm::vec3(lv.view * glm::vec4(v.position, 1.0f));
                half = std::max({half, std::abs(p.x), std::abs(p.y)});
                z_min = std::min(z_min, -p.z);
                z_max = std::max(z_max, -p.z);
            }
        }
        half *= 1.01f;
        const float margin = 0.01f * (z_max - z_min) + 1e-6f * scene_size;
        lv.near = std::max(z_min - margin, 0.0f);
        lv.far = z_max + margin;
        lv.orthographic = true;
        lv.proj = reversed_orthographic(half, lv.near, lv.far);
        lv.texel_size = 2.0f * half / static_cast<float>(map_size);
        return lv;
    }

    const glm::vec3 eye = light.position;
    lv.view = glm::lookAtRH(eye, eye + axis, up_for(axis));
    float z_max = 0.0f;
    for (const auto& prim : scene.primitives)
        for (const auto& v : prim.vertices) z_max = std::max(z_max, glm::dot(v.position - eye, axis));
    if (z_max <= 0.0f) z_max = scene_size;  // nothing in front of the light: any frustum will do
    // Surfaces within 1e-5 of the depth range of the light count as coplanar
    // with it (the Cornell box's ceiling around its emitter, which float
    // rounding puts about 1e-7 off) and are left out. Anything deeper is kept:
    // far/near may then reach 2e5, which the reversed depth resolves.
    const float coplanar = 1e-5f * z_max;
    // Every vertex in front of the light: then every occluder in front of it
    // (its projection is its vertices' hull) casts its whole shadow inside.
    float tan_half = std::tan(glm::radians(1.0f));
    for (const auto& prim : scene.primitives) {
        for (const auto& v : prim.vertices) {
            const glm::vec3 p = glm::vec3(lv.view * glm::vec4(v.position, 1.0f));
            const float z = -p.z;
            if (z > coplanar) tan_half = std::max({tan_half, std::abs(p.x) / z, std::abs(p.y) / z});
        }
    }
    tan_half = std::min(tan_half * 1.01f, std::tan(glm::radians(80.0f)));
    if (light.type == scene::LightType::spot) tan_half = std::min(tan_half, std::tan(std::min(light.outer_cone, 1.5f)));
    const float z_nearest = nearest_surface_depth(scene, lv.view, tan_half, coplanar, z_max);
    lv.near = 0.5f * z_nearest;
    lv.far = 1.01f * z_max;
    lv.proj = reversed_perspective(tan_half, lv.near, lv.far);
    lv.texel_size = 2.0f * tan_half / static_cast<float>(map_size);
    if (light.type == scene::LightType::point) {
        for (const auto& prim : scene.primitives) {
            for (const auto& v : prim.vertices) {
                const glm::vec3 p = glm::vec3(lv.view * glm::vec4(v.position, 1.0f));
                const float z = -p.z;
                if (z <= coplanar || std::max(std::abs(p.x), std::abs(p.y)) > tan_half * z) ++lv.unshadowed_vertices;
            }
        }
    }
    return lv;
}

}  // namespace xilight::render
