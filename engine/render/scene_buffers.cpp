#include "render/scene_buffers.hpp"

#include <algorithm>
#include <span>

namespace xilight::render {
namespace {

std::size_t count_indices(const scene::Scene& scene) {
    std::size_t n = 0;
    for (const auto& p : scene.primitives) n += p.indices.size();
    return n;
}

std::size_t count_vertices(const scene::Scene& scene) {
    std::size_t n = 0;
    for (const auto& p : scene.primitives) n += p.vertices.size();
    return n;
}

}  // namespace

SceneBuffers::SceneBuffers(const gpu::Context& context, const scene::Scene& scene)
    : vertices(context, count_vertices(scene) * sizeof(scene::Vertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "vertices"),
      indices(context, count_indices(scene) * sizeof(std::uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "indices") {
    VkDeviceSize vertex_offset = 0, index_offset = 0;
    std::uint32_t base_vertex = 0;
    for (const auto& prim : scene.primitives) {
        vertices.upload(std::span<const scene::Vertex>(prim.vertices), vertex_offset);
        std::vector<std::uint32_t> shifted(prim.indices);
        for (auto& i : shifted) i += base_vertex;
        indices.upload(std::span<const std::uint32_t>(shifted), index_offset);
        const scene::Material& material = scene.materials.at(prim.material);
        glm::vec3 centroid(0.0f);
        for (const scene::Vertex& v : prim.vertices) centroid += v.position / float(prim.vertices.size());
        const bool blend = material.alpha_mode == scene::AlphaMode::blend;
        const bool mask = material.alpha_mode == scene::AlphaMode::mask;
        draws.push_back({static_cast<std::uint32_t>(index_offset / sizeof(std::uint32_t)),
                         static_cast<std::uint32_t>(prim.indices.size()), prim.material, material.double_sided,
                         material.is_emissive(), blend, mask, centroid});
        has_specular = has_specular || !material.is_lambertian();
        has_blend = has_blend || blend;
        has_mask = has_mask || mask;
        has_textures = has_textures || material.is_textured();
        for (const scene::Vertex& v : prim.vertices) has_vertex_colors = has_vertex_colors || v.color != glm::vec4(1.0f);
        vertex_offset += prim.vertices.size() * sizeof(scene::Vertex);
        index_offset += shifted.size() * sizeof(std::uint32_t);
        base_vertex += static_cast<std::uint32_t>(prim.vertices.size());
    }
}

}  // namespace xilight::render
