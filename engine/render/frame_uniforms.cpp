#include "render/frame_uniforms.hpp"

#include "render/probe_volume.hpp"
#include "scene/camera.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace xilight::render {
namespace {

float light_type_code(scene::LightType type) {
    switch (type) {
    case scene::LightType::area: return 0.0f;
    case scene::LightType::point: return 1.0f;
    case scene::LightType::spot: return 2.0f;
    case scene::LightType::directional: return 3.0f;
    }
    return 0.0f;
}

}  // namespace

scene::Camera camera_for(const scene::Scene& scene, const std::optional<CameraPose>& pose) {
    if (!pose) return scene.camera;
    scene::Camera camera = scene.camera;
    camera.position = pose->position;
    camera.forward = glm::normalize(pose->target - pose->position);
    const glm::vec3 right = glm::normalize(glm::cross(camera.forward, pose->up));
    camera.up = glm::cross(right, camera.forward);
    camera.yfov = glm::radians(pose->yfov_degrees);
    const float reach = glm::distance(pose->position, scene.bounds.center()) + glm::length(scene.bounds.extent());
    camera.zfar = std::max(scene.camera.zfar, reach);
    camera.is_default = false;
    return camera;
}

CameraPose pose_of(const scene::Camera& camera) {
    return {camera.position, camera.position + camera.forward, camera.up, glm::degrees(camera.yfov)};
}

FrameUniforms make_frame_uniforms(const scene::Scene& scene, const LightView& light_view, const RenderSettings& settings,
                                  glm::vec3 ambient, float radius, const ProbeVolume* probes) {
    const scene::Light& light = scene.lights.front();
    const float aspect = static_cast<float>(settings.size.x) / static_cast<float>(settings.size.y);
    const scene::Camera camera = camera_for(scene, settings.camera);
    FrameUniforms u{};
    u.camera_view_proj = scene::projection_matrix(camera, aspect) * scene::view_matrix(camera);
    for (std::uint32_t layer = 0; layer < light_view.layers(); ++layer) u.light_views[layer] = light_view.views[layer];
    u.light_proj = light_view.proj;
    u.camera_position = glm::vec4(camera.position, 1.0f);
    u.light_position = glm::vec4(light.position, light_type_code(light.type));
    u.light_direction = glm::vec4(glm::normalize(light.direction), 0.0f);
    u.light_color = glm::vec4(light.color, 0.0f);
    u.spot_cones = glm::vec4(std::cos(light.outer_cone), std::cos(light.inner_cone), 0.0f, 0.0f);
    u.ambient = glm::vec4(ambient, 0.0f);
    u.shadow = glm::vec4(light_view.near, light_view.far, light_view.orthographic ? 1.0f : 0.0f, light_view.texel_size);
    u.seed = glm::vec4(radius, static_cast<float>(settings.samples), static_cast<float>(light_view.map_size), 0.0f);
    u.counts.y = static_cast<int>(light_view.layers());
    if (light.type == scene::LightType::area) {
        const std::size_t triangles = light.triangles.size() / 3;
        if (triangles > static_cast<std::size_t>(max_emitter_triangles)) {
            throw std::runtime_error(scene.source.string() + ": the area light '" + light.name + "' has " +
                                     std::to_string(triangles) + " triangles; at most " +
                                     std::to_string(max_emitter_triangles) + " are supported");
        }
        u.counts.x = static_cast<int>(triangles);
        for (std::size_t i = 0; i < light.triangles.size(); ++i) u.emitter[i] = glm::vec4(light.triangles[i], 1.0f);
    }
    u.sky = glm::vec4(settings.sky, 0.0f);
    if (probes) {
        const gi::ProbeGrid& grid = probes->grid();
        u.probe_origin = glm::vec4(grid.origin, probes->max_distance());
        u.probe_spacing = glm::vec4(grid.spacing, probe_bias * grid.min_spacing());
        u.probe_counts = glm::uvec4(grid.counts, probes->rays());
        u.probe_atlas = glm::uvec4(probes->irradiance_layout().columns, probes->irradiance_layout().interior,
                                   probes->depth_layout().interior, grid.probe_count());
        u.probe_atlas_size = glm::vec4(probes->irradiance_layout().width(), probes->irradiance_layout().height(),
                                       probes->depth_layout().width(), probes->depth_layout().height());
        u.gi = glm::vec4(settings.probes.tolerance, static_cast<float>(probes->max_updates()), settings.size.x, settings.size.y);
    }
    return u;
}

}  // namespace xilight::render
