#include "gi/scene_bvh.hpp"

namespace xilight::gi {

SceneBvh build_scene_bvh(const scene::Scene& scene, const std::vector<bool>& direct_lights) {
    // Emitters sit in other surfaces (the Cornell box's light in its ceiling):
    // as a path tracer is given them, a hair in front, so that rays find them.
    const float lift = 1e-4f * glm::length(scene.bounds.extent());
    std::vector<Triangle> triangles;
    std::vector<SurfaceInfo> surfaces;
    for (std::size_t p = 0; p < scene.primitives.size(); ++p) {
        const scene::Primitive& prim = scene.primitives[p];
        const scene::Material& m = scene.materials.at(prim.material);
        const bool light = p < direct_lights.size() && direct_lights[p];
        // The probes' rays see a surface's colours averaged over its textures.
        const glm::vec3 albedo = scene::mean_base_color(scene, m) * (1.0f - m.metallic);
        const glm::vec3 emission = scene::mean_emission(scene, m);
        for (std::size_t t = 0; t < prim.triangle_count(); ++t) {
            const scene::Vertex& a = prim.corner(t, 0);
            const scene::Vertex& b = prim.corner(t, 1);
            const scene::Vertex& c = prim.corner(t, 2);
            glm::vec3 offset(0.0f);
            const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
            if (m.is_emissive() && glm::length(face) > 0.0f) offset = lift * glm::normalize(face);
            triangles.push_back({a.position + offset, b.position + offset, c.position + offset,
                                 static_cast<std::uint32_t>(surfaces.size())});
            const glm::vec3 vertex_color = (glm::vec3(a.color) + glm::vec3(b.color) + glm::vec3(c.color)) / 3.0f;
            surfaces.push_back({{a.normal, b.normal, c.normal}, albedo * vertex_color, light ? glm::vec3(0.0f) : emission,
                                m.double_sided});
        }
    }
    Bvh bvh(triangles);
    return {std::move(triangles), std::move(bvh), std::move(surfaces)};
}

}  // namespace xilight::gi
