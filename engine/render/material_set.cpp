#include "render/material_set.hpp"

#include "gpu/layouts.hpp"
#include "lighting/brdf.hpp"
#include "render/bindings.hpp"

#include <algorithm>
#include <array>
#include <iterator>
#include <stdexcept>
#include <string>

namespace xilight::render {

namespace {

VkDeviceSize block_stride(const gpu::Context& context) {
    VkPhysicalDeviceProperties properties{};
    vkGetPhysicalDeviceProperties(context.physical_device(), &properties);
    const VkDeviceSize align = std::max<VkDeviceSize>(properties.limits.minUniformBufferOffsetAlignment, 16);
    return (sizeof(MaterialBlock) + align - 1) / align * align;
}

// material.glsl's SheenTables: brdf.glsl's tables, four values to a vec4.
constexpr std::size_t sheen_table_values = std::size(shading::gltf_sheen_tables);
constexpr VkDeviceSize sheen_tables_size = (sheen_table_values + 3) / 4 * sizeof(glm::vec4);

bool has_sheen(const scene::Scene& scene) {
    return std::any_of(scene.materials.begin(), scene.materials.end(), [](const scene::Material& m) { return m.has_sheen(); });
}

}  // namespace

MaterialBlock material_block(const scene::Material& m) {
    MaterialBlock block{};
    block.base_color = glm::vec4(m.base_color, m.alpha);
    block.emission = glm::vec4(m.emission, 0.0f);
    block.factors = glm::vec4(m.metallic, m.roughness, m.normal_scale, m.occlusion_strength);
    block.alpha = glm::vec4(m.alpha_cutoff, float(static_cast<int>(m.alpha_mode)), m.double_sided ? 1.0f : 0.0f, 0.0f);
    block.flags = glm::ivec4(0, 0, m.is_lambertian() ? 1 : 0, m.unlit ? 1 : 0);
    block.clearcoat = glm::vec4(m.clearcoat, m.clearcoat_roughness, m.clearcoat_normal_scale, 0.0f);
    block.specular = glm::vec4(m.unclamped_dielectric_f0(), m.specular);  // material.glsl clamps
    block.sheen = glm::vec4(m.sheen_color, m.sheen_roughness);
    const auto slots = m.texture_slots();
    for (std::uint32_t t = 0; t < material_texture_slots; ++t) {
        const scene::TextureRef& ref = *slots[t].ref;
        if (ref.present()) block.flags.x |= 1 << t;
        if (ref.present() && ref.texcoord == 1) block.flags.y |= 1 << t;
        // glm is column-major: a row of the affine transform is (m[0][r], m[1][r], m[2][r]).
        for (int row = 0; row < 2; ++row) {
            block.transform[2 * t + std::uint32_t(row)] =
                glm::vec4(ref.transform[0][row], ref.transform[1][row], ref.transform[2][row], 0.0f);
        }
    }
    return block;
}

MaterialSet::MaterialSet(const gpu::Context& context, const scene::Scene& scene) : device_(context.device()) {
    try {
        const std::array<std::uint8_t, 4> white{255, 255, 255, 255};
        blank_ = std::make_unique<gpu::Texture>(context, gpu::TexturePixels{1, 1, white}, false, "blank texture");

        const VkDeviceSize stride = block_stride(context);
        const std::size_t count = scene.materials.size();
        // The sheen's tables follow the blocks when a material has a sheen.
        // Otherwise binding 2 is given the first block, which no shader reads
        // there: the tables are read only for a material with a sheen colour.
        const bool sheen = has_sheen(scene);
        const VkDeviceSize tables_offset = stride * count;
        blocks_ = std::make_unique<gpu::Buffer>(context, tables_offset + (sheen ? sheen_tables_size : 0),
                                                VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "material blocks");
        for (std::size_t i = 0; i < count; ++i) {
            const MaterialBlock block = material_block(scene.materials[i]);
            blocks_->upload(std::span<const MaterialBlock>(&block, 1), stride * i);
        }
        if (sheen) blocks_->upload(std::span<const float>(shading::gltf_sheen_tables), tables_offset);
        const VkDescriptorBufferInfo tables = sheen ? VkDescriptorBufferInfo{blocks_->handle(), tables_offset, sheen_tables_size}
                                                    : VkDescriptorBufferInfo{blocks_->handle(), 0, sizeof(MaterialBlock)};

        const std::array<VkDescriptorSetLayoutBinding, 3> bindings{{
            {binding::material_textures, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, material_texture_slots,
             VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
            {binding::material_block, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
            {binding::material_sheen_tables, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}}};
        layout_ = gpu::create_set_layout(device_, {bindings.begin(), bindings.end()}, "materials");
        const std::array<VkDescriptorPoolSize, 2> sizes{{
            {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, std::uint32_t(count) * material_texture_slots},
            {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2 * std::uint32_t(count)}}};
        const VkDescriptorPoolCreateInfo pool_info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                                   .maxSets = std::uint32_t(count),
                                                   .poolSizeCount = std::uint32_t(sizes.size()),
                                                   .pPoolSizes = sizes.data()};
        gpu::check(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool_), "creating the materials' descriptor pool");
        const std::vector<VkDescriptorSetLayout> layouts(count, layout_);
        sets_.resize(count);
        const VkDescriptorSetAllocateInfo allocate{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                                   .descriptorPool = pool_,
                                                   .descriptorSetCount = std::uint32_t(count),
                                                   .pSetLayouts = layouts.data()};
        gpu::check(vkAllocateDescriptorSets(device_, &allocate, sets_.data()), "allocating the materials' descriptor sets");

        for (std::size_t i = 0; i < count; ++i) {
            const auto slots = scene.materials[i].texture_slots();
            std::array<VkDescriptorImageInfo, material_texture_slots> images{};
            for (std::uint32_t t = 0; t < material_texture_slots; ++t) {
                const scene::TextureRef& ref = *slots[t].ref;
                if (!ref.present()) {
                    images[t] = {sampler(context, {}).handle(), blank_->view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                    continue;
                }
                const scene::Texture& source = scene.textures.at(std::size_t(ref.texture));
                images[t] = {sampler(context, source).handle(), texture(context, scene, source.image, slots[t].srgb).view(),
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            }
            const VkDescriptorBufferInfo block{blocks_->handle(), stride * i, sizeof(MaterialBlock)};
            const std::array<VkWriteDescriptorSet, 3> writes{{
                {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, .dstSet = sets_[i], .dstBinding = binding::material_textures,
                 .descriptorCount = material_texture_slots, .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                 .pImageInfo = images.data()},
                {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, .dstSet = sets_[i], .dstBinding = binding::material_block,
                 .descriptorCount = 1, .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, .pBufferInfo = &block},
                {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, .dstSet = sets_[i], .dstBinding = binding::material_sheen_tables,
                 .descriptorCount = 1, .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, .pBufferInfo = &tables}}};
            vkUpdateDescriptorSets(device_, std::uint32_t(writes.size()), writes.data(), 0, nullptr);
        }
    } catch (...) {
        release();
        throw;
    }
}

MaterialSet::~MaterialSet() { release(); }

void MaterialSet::release() {
    if (pool_) vkDestroyDescriptorPool(device_, pool_, nullptr);
    if (layout_) vkDestroyDescriptorSetLayout(device_, layout_, nullptr);
    pool_ = VK_NULL_HANDLE;
    layout_ = VK_NULL_HANDLE;
}

const gpu::Texture& MaterialSet::texture(const gpu::Context& context, const scene::Scene& scene, std::uint32_t image,
                                         bool srgb) {
    auto& slot = textures_[{image, srgb}];
    if (!slot) {
        const scene::Image& source = scene.images.at(image);
        const std::string name = scene.source.string() + ": " + source.name;
        slot = std::make_unique<gpu::Texture>(context, gpu::TexturePixels{source.width, source.height, source.rgba}, srgb,
                                              name);
    }
    return *slot;
}

const gpu::Sampler& MaterialSet::sampler(const gpu::Context& context, const scene::Texture& texture) {
    const gpu::SamplerSettings settings =
        gpu::sampler_settings_from_gltf(texture.mag_filter, texture.min_filter, texture.wrap_s, texture.wrap_t);
    const auto found = std::find_if(samplers_.begin(), samplers_.end(), [&](const auto& s) { return s.first == settings; });
    if (found != samplers_.end()) return *found->second;
    samplers_.emplace_back(settings, std::make_unique<gpu::Sampler>(context, settings,
                                                                    "glTF sampler " + std::to_string(samplers_.size())));
    return *samplers_.back().second;
}

}  // namespace xilight::render
