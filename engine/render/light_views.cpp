#include "render/light_views.hpp"

#include "lighting/light_samples.hpp"
#include "lighting/shadow_casting.hpp"
#include "render/camera_pose.hpp"
#include "render/cascades.hpp"
#include "render/light_coverage.hpp"
#include "render/frame_uniforms.hpp"

#include <algorithm>
#include <cmath>

namespace xilight::render {
namespace {

// The points in an order whose first four span the set: the one farthest
// from their centre, then each next the one farthest from those before it.
// The soft test asks these four first (shaders/shadow_test.glsl).
std::vector<glm::vec3> outermost_first(std::vector<glm::vec3> points) {
    glm::vec3 centre(0.0f);
    for (const glm::vec3& p : points) centre += p / static_cast<float>(points.size());
    std::vector<float> nearest(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) nearest[i] = glm::distance(points[i], centre);
    for (std::size_t chosen = 0; chosen < points.size(); ++chosen) {
        const std::size_t far = std::max_element(nearest.begin() + chosen, nearest.end()) - nearest.begin();
        std::swap(points[chosen], points[far]);
        std::swap(nearest[chosen], nearest[far]);
        for (std::size_t i = chosen + 1; i < points.size(); ++i) {
            const float d = glm::distance(points[i], points[chosen]);
            nearest[i] = chosen == 0 ? d : std::min(nearest[i], d);
        }
    }
    return points;
}

// What soft spreads a light's eyes over, as triangles: an area light's
// emitter; for a point or spot light with a radius, the disc of that radius
// across its axis (the ball's outline seen along the axis); none for others.
std::vector<glm::vec3> sampled_emitter(const scene::Scene& scene, const scene::Light& light) {
    if (light.type == scene::LightType::area) return light.triangles;
    if (light.type == scene::LightType::directional || !(light.radius > 0.0f)) return {};
    return lighting::disc_triangles(light.position, light_axis(scene, light), light.radius);
}

}  // namespace

std::vector<LightView> fit_light_views(const scene::Scene& scene, const RenderSettings& settings,
                                       std::vector<std::string>& notes) {
    std::vector<LightView> views;
    SceneOccluders occluders(scene);  // one BVH for every light's coverage test
    const std::size_t count = std::min(scene.lights.size(), static_cast<std::size_t>(max_lights));
    std::uint32_t layers = 0;
    for (std::size_t l = 0; l < count; ++l) {
        const scene::Light& light = scene.lights[l];
        const lighting::ShadowCasting casting = settings.technique == Technique::phong
                                                    ? lighting::ShadowCasting::none
                                                    : lighting::shadow_casting(scene, light);
        if (casting == lighting::ShadowCasting::none) {
            views.emplace_back();
            continue;
        }
        const glm::vec3 own_eye = light.position;
        LightView view = fit_light_view(occluders, light, settings.shadow_map, std::span(&own_eye, 1));
        if (light.type == scene::LightType::directional) {
            view = cascaded(std::move(view), scene, camera_for(scene, settings.camera), settings.aspect());
        }
        const std::vector<glm::vec3> emitter = sampled_emitter(scene, light);
        if (settings.technique == Technique::soft && !emitter.empty() && settings.light_samples > 1) {
            // Room left after keeping a cube's worth for each light after this one.
            const int spare = max_shadow_layers - static_cast<int>(layers) - 6 * static_cast<int>(count - l - 1);
            const auto samples = static_cast<std::uint32_t>(
                std::clamp(spare / static_cast<int>(view.faces), 1, static_cast<int>(settings.light_samples)));
            if (samples < settings.light_samples) {
                notes.push_back("the light '" + light.name + "' gets " + std::to_string(samples) +
                                " light samples, not " + std::to_string(settings.light_samples) +
                                ": the frame holds " + std::to_string(max_shadow_layers) + " shadow-map layers");
            }
            if (samples > 1) {
                const auto side = static_cast<std::uint32_t>(std::ceil(std::sqrt(static_cast<double>(samples))));
                const std::vector<glm::vec3> eyes = outermost_first(lighting::area_light_samples(emitter, samples));
                view = fit_light_view(occluders, light, std::max(settings.shadow_map / side, 16u), eyes);
            }
        }
        view.shadowing_unchecked = casting == lighting::ShadowCasting::unchecked;
        layers += view.layers();
        views.push_back(std::move(view));
    }
    return views;
}

}  // namespace xilight::render
