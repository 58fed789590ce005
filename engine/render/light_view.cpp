#include "render/light_view.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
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
        lv.proj = flip_y(glm::orthoRH_ZO(-half, half, -half, half, lv.near, lv.far));
        lv.texel_size = 2.0f * half / static_cast<float>(map_size);
        return lv;
    }

    const glm::vec3 eye = light.position;
    lv.view = glm::lookAtRH(eye, eye + axis, up_for(axis));
    float z_max = 0.0f;
    for (const auto& prim : scene.primitives)
        for (const auto& v : prim.vertices) z_max = std::max(z_max, glm::dot(v.position - eye, axis));
    if (z_max <= 0.0f) z_max = scene_size;  // nothing in front of the light: any frustum will do
    float tan_half = std::tan(glm::radians(1.0f));
    float z_nearest = z_max;
    for (const auto& prim : scene.primitives) {
        for (const auto& v : prim.vertices) {
            const glm::vec3 p = glm::vec3(lv.view * glm::vec4(v.position, 1.0f));
            const float z = -p.z;
            if (z > 1e-3f * z_max) z_nearest = std::min(z_nearest, z);
            if (z >= 0.25f * z_max) tan_half = std::max({tan_half, std::abs(p.x) / z, std::abs(p.y) / z});
        }
    }
    tan_half = std::min(tan_half * 1.01f, std::tan(glm::radians(80.0f)));
    if (light.type == scene::LightType::spot) tan_half = std::min(tan_half, std::tan(std::min(light.outer_cone, 1.5f)));
    lv.near = std::max(0.5f * z_nearest, 1e-4f * z_max);
    lv.far = 1.01f * z_max;
    lv.proj = flip_y(glm::perspectiveRH_ZO(2.0f * std::atan(tan_half), 1.0f, lv.near, lv.far));
    lv.texel_size = 2.0f * tan_half / static_cast<float>(map_size);
    return lv;
}

}  // namespace xilight::render
