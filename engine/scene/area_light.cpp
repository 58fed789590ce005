#include "scene/area_light.hpp"

namespace xilight::scene {

Light make_area_light(const Primitive& primitive, std::size_t index, const Material& material, std::string name) {
    Light light;
    light.name = std::move(name);
    light.type = LightType::area;
    light.emitter = index;
    light.color = material.emission;
    light.triangles.reserve(primitive.indices.size());

    glm::vec3 normal_sum(0.0f);
    glm::vec3 largest_normal(0.0f);
    glm::vec3 weighted_centroids(0.0f);
    float total_area = 0.0f;
    for (std::size_t t = 0; t < primitive.triangle_count(); ++t) {
        const glm::vec3 a = primitive.corner(t, 0).position;
        const glm::vec3 b = primitive.corner(t, 1).position;
        const glm::vec3 c = primitive.corner(t, 2).position;
        light.triangles.insert(light.triangles.end(), {a, b, c});

        const glm::vec3 doubled_area_normal = glm::cross(b - a, c - a);
        const float area = 0.5f * glm::length(doubled_area_normal);
        normal_sum += doubled_area_normal;
        if (glm::length(doubled_area_normal) > glm::length(largest_normal)) largest_normal = doubled_area_normal;
        weighted_centroids += area * (a + b + c) / 3.0f;
        total_area += area;
    }
    light.position = weighted_centroids / total_area;
    // Opposite faces of a closed emitter cancel; below this the sum is rounding noise.
    const bool cancels = glm::length(normal_sum) <= 1e-4f * 2.0f * total_area;
    light.direction = glm::normalize(cancels ? largest_normal : normal_sum);
    return light;
}

}  // namespace xilight::scene
