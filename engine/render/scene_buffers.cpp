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

bool is_glossy(const scene::Material& m) { return m.roughness < 1.0f || m.metallic > 0.0f; }

}  // namespace

MaterialConstants material_constants(const scene::Material& m) {
    MaterialConstants c{};
    c.base_color = glm::vec4(m.base_color * (1.0f - m.metallic), m.double_sided ? 1.0f : 0.0f);
    c.emission = glm::vec4(m.emission, 0.0f);
    if (is_glossy(m)) {
        const float alpha = std::max(m.roughness * m.roughness, 1e-3f);
        const float exponent = std::clamp(2.0f / (alpha * alpha) - 2.0f, 1.0f, 1e4f);
        c.specular = glm::vec4(glm::mix(glm::vec3(0.04f), m.base_color, m.metallic), exponent);
    }
    return c;
}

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
        draws.push_back({static_cast<std::uint32_t>(index_offset / sizeof(std::uint32_t)),
                         static_cast<std::uint32_t>(prim.indices.size()), material.double_sided,
                         material_constants(material)});
        has_specular = has_specular || is_glossy(material);
        vertex_offset += prim.vertices.size() * sizeof(scene::Vertex);
        index_offset += shifted.size() * sizeof(std::uint32_t);
        base_vertex += static_cast<std::uint32_t>(prim.vertices.size());
    }
}

}  // namespace xilight::render
