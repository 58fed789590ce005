#include "render/frame_uniforms.hpp"

#include "lighting/area_light.hpp"
#include "scene/camera.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace xilight::render {
namespace {

// frame_block.glsl's LIGHT_* codes, as Light::position.w holds them.
float light_type_code(scene::LightType type) {
    switch (type) {
    case scene::LightType::area: return float(LIGHT_AREA);
    case scene::LightType::point: return float(LIGHT_POINT);
    case scene::LightType::spot: return float(LIGHT_SPOT);
    case scene::LightType::directional: return float(LIGHT_DIRECTIONAL);
    }
    return 0.0f;
}

// The light's size for PCSS and soft: an area light's is the radius of a
// disc of its area; a point or spot light's its radius (0: a point).
float light_radius(const scene::Light& light) {
    if (light.type != scene::LightType::area) return light.radius;
    return static_cast<float>(std::sqrt(lighting::triangle_list_area(light.triangles) / 3.14159265358979));
}

}  // namespace

FrameUniforms make_frame_uniforms(const scene::Scene& scene, std::span<const LightView> light_views,
                                  const RenderSettings& settings, glm::vec3 ambient, float radius) {
    if (light_views.size() > static_cast<std::size_t>(max_lights) || light_views.size() > scene.lights.size()) {
        throw std::logic_error("make_frame_uniforms: more light views than the frame or the scene has lights");
    }
    const float aspect = static_cast<float>(settings.size.x) / static_cast<float>(settings.size.y);
    const scene::Camera camera = camera_for(scene, settings.camera);
    FrameUniforms u{};
    u.camera_view_proj = scene::projection_matrix(camera, aspect) * scene::view_matrix(camera);
    u.camera_position = glm::vec4(camera.position, 1.0f);
    u.camera_forward = glm::vec4(camera.forward, camera.orthographic() ? 1.0f : 0.0f);
    u.ambient = glm::vec4(ambient, 0.0f);
    u.seed = glm::vec4(radius, static_cast<float>(settings.samples), static_cast<float>(settings.pcf_size), 0.0f);
    u.counts.x = static_cast<int>(light_views.size());
    int layer = 0, triangle = 0;
    for (std::size_t i = 0; i < light_views.size(); ++i) {
        const scene::Light& light = scene.lights[i];
        const LightView& view = light_views[i];
        LightUniforms& l = u.lights[i];
        l.proj = view.proj;
        l.position = glm::vec4(light.position, light_type_code(light.type));
        l.direction = glm::vec4(glm::normalize(light.direction), 0.0f);
        l.color = glm::vec4(light.color, 0.0f);
        l.cones = glm::vec4(std::cos(light.outer_cone), std::cos(light.inner_cone), light_radius(light), 0.0f);
        l.shadow = glm::vec4(view.near, view.far, view.orthographic ? 1.0f : 0.0f, view.texel_size);
        if (layer + view.layers() > static_cast<std::size_t>(max_shadow_layers)) {
            throw std::logic_error("make_frame_uniforms: more shadow-map layers than the frame holds");
        }
        l.layers = glm::ivec4(layer, static_cast<int>(view.faces), static_cast<int>(view.map_size),
                              static_cast<int>(view.eyes.size()));
        for (std::size_t v = 0; v < view.views.size(); ++v) {
            u.layer_eye[layer] = glm::vec4(view.eyes[v / view.faces], static_cast<float>(i));
            u.light_views[layer++] = view.views[v];
        }
        if (light.type != scene::LightType::area) continue;
        const std::size_t triangles = light.triangles.size() / 3;
        if (triangle + triangles > static_cast<std::size_t>(max_emitter_triangles)) {
            const std::string count = std::to_string(triangle + triangles);
            throw std::runtime_error(scene.source.string() + ": " +
                                     (triangle == 0 ? "the area light '" + light.name + "' has " + count + " triangles"
                                                    : "the area lights have " + count + " triangles with '" +
                                                          light.name + "'") +
                                     "; at most " + std::to_string(max_emitter_triangles) + " are supported");
        }
        l.emitter = glm::ivec4(triangle, static_cast<int>(triangles), 0, 0);
        for (std::size_t c = 0; c < light.triangles.size(); ++c) u.emitter[3 * triangle + c] = glm::vec4(light.triangles[c], 1.0f);
        triangle += static_cast<int>(triangles);
    }
    return u;
}

}  // namespace xilight::render
