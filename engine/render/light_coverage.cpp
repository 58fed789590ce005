#include "render/light_coverage.hpp"

#include "gi/bvh.hpp"
#include "gi/octahedral.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace xilight::render {
namespace {

constexpr std::uint32_t direction_count = 1u << 16;

std::vector<gi::Triangle> triangles_of(const scene::Scene& scene) {
    std::vector<gi::Triangle> triangles;
    for (const auto& prim : scene.primitives) {
        for (std::size_t t = 0; t < prim.triangle_count(); ++t) {
            triangles.push_back({prim.corner(t, 0).position, prim.corner(t, 1).position, prim.corner(t, 2).position,
                                 static_cast<std::uint32_t>(triangles.size())});
        }
    }
    return triangles;
}

}  // namespace

const gi::Bvh& SceneOccluders::bvh() {
    if (!bvh_) bvh_.emplace(triangles_of(scene_));
    return *bvh_;
}

bool shadows_outside_frustum(SceneOccluders& occluders, const scene::Light& light, const glm::mat4& view,
                             float tan_half, float coplanar) {
    const scene::Scene& scene = occluders.scene();
    const glm::vec3 axis = -glm::vec3(view[0][2], view[1][2], view[2][2]);  // the view looks down -z
    const float cos_cone = light.type == scene::LightType::spot ? std::cos(light.outer_cone) : -1.0f;
    const float scene_size = glm::length(scene.bounds.extent());
    // Past the light's own surface (an emitter lies in a ceiling): rounding there is no second surface.
    const float start = 1e-4f * scene_size;
    // Nothing outside the frustum, nothing to trace.
    const bool all_inside = std::all_of(scene.primitives.begin(), scene.primitives.end(), [&](const auto& prim) {
        return std::all_of(prim.vertices.begin(), prim.vertices.end(), [&](const auto& vertex) {
            const glm::vec3 p = glm::vec3(view * glm::vec4(vertex.position, 1.0f));
            return -p.z > coplanar && std::max(std::abs(p.x), std::abs(p.y)) <= -p.z * tan_half;
        });
    });
    if (all_inside) return false;
    const gi::Bvh& bvh = occluders.bvh();
    auto depth = [&](glm::vec3 p) { return glm::dot(p - light.position, axis); };
    for (const glm::vec3& d : gi::sphere_directions(direction_count)) {
        const glm::vec3 v = glm::mat3(view) * d;
        const float z = -v.z;
        const bool lit = light.type == scene::LightType::point ||
                         (z > 0.0f && (light.type != scene::LightType::spot || z >= cos_cone));
        if (!lit || (z > 0.0f && std::max(std::abs(v.x), std::abs(v.y)) <= tan_half * z)) continue;
        // The first two surfaces along the ray that are not in the light's plane.
        int met = 0;
        float t = start;
        while (met < 2) {
            const gi::Hit hit = bvh.closest(light.position, d, t);
            if (!hit.hit()) break;
            if (std::abs(depth(light.position + d * hit.distance)) > coplanar || light.type == scene::LightType::point) {
                ++met;
            }
            // Beyond this surface by a thousandth of the distance: corners, where two walls meet, are one surface.
            t = hit.distance * 1.001f + start;
        }
        if (met == 2) return true;
    }
    return false;
}

}  // namespace xilight::render
