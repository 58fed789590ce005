#include "lighting/ambient.hpp"

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <cstddef>

namespace xilight::lighting {
namespace {

// Above this mean reflectance the series ρ̄ + ρ̄² + ... (no absorption) would
// diverge; real materials never reach 1, so an input this bright is clamped
// to a very white but still absorbing surface.
constexpr float max_mean_reflectance = 0.99f;

// Calls visit(material, area) for every triangle of the scene. Sums are kept
// in double: a scene can have millions of triangles of very different sizes.
template <typename Visit>
void for_each_triangle(const scene::Scene& scene, const Visit& visit)
{
    for (const scene::Primitive& primitive : scene.primitives) {
        const scene::Material& material = scene.materials.at(primitive.material);
        for (std::size_t t = 0; t < primitive.triangle_count(); ++t) {
            const glm::dvec3 a = primitive.corner(t, 0).position;
            const glm::dvec3 b = primitive.corner(t, 1).position;
            const glm::dvec3 c = primitive.corner(t, 2).position;
            visit(material, 0.5 * glm::length(glm::cross(b - a, c - a)));
        }
    }
}

// Area of an axis-aligned box's shadow on a plane perpendicular to the unit
// direction d: each pair of faces projects with |cos| of its normal to d.
double projected_box_area(const scene::Bounds& bounds, glm::dvec3 d)
{
    const glm::dvec3 extent = bounds.extent();
    return std::abs(d.x) * extent.y * extent.z + std::abs(d.y) * extent.x * extent.z +
           std::abs(d.z) * extent.x * extent.y;
}

}  // namespace

glm::vec3 emitted_power(const scene::Scene& scene)
{
    const double pi = glm::pi<double>();
    glm::dvec3 power(0.0);
    for_each_triangle(scene, [&](const scene::Material& material, double area) {
        if (material.is_emissive())
            power += pi * glm::dvec3(scene::mean_emission(scene, material)) * area;  // Lambertian: exitance π L
    });
    for (const scene::Light& light : scene.lights) {
        const glm::dvec3 color(light.color);
        switch (light.type) {
        case scene::LightType::point:
        case scene::LightType::spot:
            power += 4.0 * pi * color;  // intensity I over the full sphere
            break;
        case scene::LightType::directional: {
            const double length = glm::length(glm::dvec3(light.direction));
            if (length > 0.0)
                power += color * projected_box_area(scene.bounds, glm::dvec3(light.direction) / length);
            break;
        }
        case scene::LightType::area:
            break;  // counted through its emissive triangles
        }
    }
    return glm::vec3(power);
}

glm::vec3 mean_reflectance(const scene::Scene& scene)
{
    glm::dvec3 weighted(0.0);
    double area_sum = 0.0;
    for_each_triangle(scene, [&](const scene::Material& material, double area) {
        if (!material.is_emissive()) {
            weighted += glm::dvec3(scene::mean_base_color(scene, material)) * area;
            area_sum += area;
        }
    });
    return area_sum > 0.0 ? glm::vec3(weighted / area_sum) : glm::vec3(0.0f);
}

float surface_area(const scene::Scene& scene)
{
    double area_sum = 0.0;
    for_each_triangle(scene, [&](const scene::Material& material, double area) {
        if (!material.is_emissive())
            area_sum += area;
    });
    return static_cast<float>(area_sum);
}

glm::vec3 default_ambient_irradiance(const scene::Scene& scene)
{
    const float area = surface_area(scene);
    if (!(area > 0.0f))
        return glm::vec3(0.0f);
    const glm::vec3 reflectance = glm::clamp(mean_reflectance(scene), 0.0f, max_mean_reflectance);
    return emitted_power(scene) * reflectance / (area * (1.0f - reflectance));
}

}  // namespace xilight::lighting
