// The scene's geometry on the GPU and the draws that render it.
#pragma once

#include "gpu/buffer.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace xilight::render {

// Push constants of the forward pass (forward.frag's Material block).
struct MaterialConstants {
    glm::vec4 base_color;  // rgb diffuse albedo
    glm::vec4 emission;    // rgb radiance
    glm::vec4 specular;    // rgb k_s, a: Phong exponent
};

struct Draw {
    std::uint32_t first_index = 0;
    std::uint32_t index_count = 0;
    bool double_sided = false;
    MaterialConstants material{};
};

struct SceneBuffers {
    SceneBuffers(const gpu::Context& context, const scene::Scene& scene);

    gpu::Buffer vertices;  // scene::Vertex, interleaved position and normal
    gpu::Buffer indices;   // uint32
    std::vector<Draw> draws;
    bool has_specular = false;  // some material is glossy or metallic
};

// Lambertian materials get no specular term; glossy ones a normalised Phong
// lobe with k_s from the metal-rough model and exponent 2 / alpha^2 - 2.
MaterialConstants material_constants(const scene::Material& material);

}  // namespace xilight::render
