// The scene's geometry on the GPU and the draws that render it.
#pragma once

#include "gpu/buffer.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace xilight::render {

struct Draw {
    std::uint32_t first_index = 0;
    std::uint32_t index_count = 0;
    std::uint32_t material = 0;  // index into the scene's materials: its set in MaterialSet
    bool double_sided = false;
    bool emitter = false;        // drawn with a depth bias towards the camera
    bool blend = false;          // alphaMode BLEND: drawn after the others, back to front
    bool mask = false;           // alphaMode MASK: its shadows have its holes
    glm::vec3 centroid{0.0f};    // of its vertices, for that order
};

struct SceneBuffers {
    SceneBuffers(const gpu::Context& context, const scene::Scene& scene);

    gpu::Buffer vertices;  // scene::Vertex, interleaved
    gpu::Buffer indices;   // uint32
    std::vector<Draw> draws;
    bool has_specular = false;  // some material is not Lambertian (scene::Material::is_lambertian)
    bool has_blend = false;     // some material blends
    bool has_mask = false;      // some material has alphaMode MASK
    bool has_textures = false;  // some material has a texture
    bool has_vertex_colors = false;  // some vertex's colour is not white
};

}  // namespace xilight::render
