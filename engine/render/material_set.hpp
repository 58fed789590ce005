// Set 1 of the forward pass: each glTF material's factors and textures
// (shaders/material.glsl's MaterialBlock and material_textures) and the
// sheen's tables (SheenTables), one
// descriptor set per material. Made once with the renderer: the textures are
// immutable after their upload, so, like the pipelines, they live outside the
// frame graph, which synchronises what the frame writes.
#pragma once

#include "gpu/buffer.hpp"
#include "gpu/sampler.hpp"
#include "gpu/sampler_settings.hpp"
#include "gpu/texture.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <map>
#include <memory>
#include <tuple>
#include <utility>
#include <vector>

namespace xilight::render {

// The texture slots, scene::Material::texture_slots() in material_block.glsl's
// TEXTURE_* order.
inline constexpr std::uint32_t material_texture_slots =
    std::tuple_size_v<decltype(std::declval<scene::Material>().texture_slots())>;

// shaders/material_block.glsl, what the shaders read of a material,
// compiled as C++ with GLM's types (its members are the shaders' own lines).
namespace shader_blocks {
using namespace glm;
#define MATERIAL_BLOCK_BEGIN struct MaterialBlock {
#define MATERIAL_BLOCK_END };
#include "material_block.glsl"
#undef MATERIAL_BLOCK_BEGIN
#undef MATERIAL_BLOCK_END
}  // namespace shader_blocks

using MaterialBlock = shader_blocks::MaterialBlock;
static_assert(TEXTURE_SLOTS == material_texture_slots, "material_block.glsl's TEXTURE_* are Material::texture_slots()");

// What the shader reads of `material` (pure; the unit tests check it).
MaterialBlock material_block(const scene::Material& material);

class MaterialSet {
public:
    // Throws naming the scene file and the image when a texture is larger
    // than the device allows.
    MaterialSet(const gpu::Context& context, const scene::Scene& scene);
    ~MaterialSet();
    MaterialSet(const MaterialSet&) = delete;
    MaterialSet& operator=(const MaterialSet&) = delete;

    VkDescriptorSetLayout layout() const { return layout_; }
    VkDescriptorSet set(std::uint32_t material) const { return sets_.at(material); }

private:
    const gpu::Texture& texture(const gpu::Context& context, const scene::Scene& scene, std::uint32_t image, bool srgb);
    const gpu::Sampler& sampler(const gpu::Context& context, const scene::Texture& texture);
    void release();

    VkDevice device_;
    std::map<std::pair<std::uint32_t, bool>, std::unique_ptr<gpu::Texture>> textures_;  // (image, sRGB)
    std::vector<std::pair<gpu::SamplerSettings, std::unique_ptr<gpu::Sampler>>> samplers_;
    std::unique_ptr<gpu::Texture> blank_;  // bound to absent slots, never read
    std::unique_ptr<gpu::Buffer> blocks_;  // one MaterialBlock per material, at aligned offsets
    VkDescriptorSetLayout layout_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> sets_;
};

}  // namespace xilight::render
