#include "xilight/graph/resources.hpp"
#include "xilight/graph/usage.hpp"

#include <algorithm>
#include <array>
#include <cstddef>

namespace xilight::graph {
namespace {

// Reads of images share READ_ONLY_OPTIMAL and attachments ATTACHMENT_OPTIMAL
// (Vulkan 1.3), so two reads of one image in different ways never need a
// layout change between them.
constexpr VkPipelineStageFlags2 fragment_tests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkPipelineStageFlags2 vertex = VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT;
constexpr VkPipelineStageFlags2 fragment = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
constexpr VkPipelineStageFlags2 compute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkAccessFlags2 storage_read = VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
constexpr VkAccessFlags2 storage_write = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
constexpr VkImageLayout general = VK_IMAGE_LAYOUT_GENERAL;
constexpr VkImageLayout read_only = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
constexpr VkImageLayout attachment = VK_IMAGE_LAYOUT_ATTACHMENT_OPTIMAL;
constexpr VkImageUsageFlags storage_image = VK_IMAGE_USAGE_STORAGE_BIT;
constexpr VkBufferUsageFlags storage_buffer = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

// name, stages, access, layout, writes, attachment, image usage, buffer usage, reads
constexpr std::array<UsageInfo, 23> table = {{
    {"color_attachment", VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
     VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, attachment, true, true,
     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0, false},
    {"depth_attachment", fragment_tests,
     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, attachment, true,
     true, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0, false},
    {"depth_read", fragment_tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, read_only, false, true,
     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0, true},
    {"resolve_attachment", VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
     attachment, true, true, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0, false},
    {"sampled_vertex", vertex, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, read_only, false, false, VK_IMAGE_USAGE_SAMPLED_BIT,
     0, true},
    {"sampled_fragment", fragment, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, read_only, false, false,
     VK_IMAGE_USAGE_SAMPLED_BIT, 0, true},
    {"sampled_compute", compute, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, read_only, false, false,
     VK_IMAGE_USAGE_SAMPLED_BIT, 0, true},
    {"storage_read_vertex", vertex, storage_read, general, false, false, storage_image, storage_buffer, true},
    {"storage_read_fragment", fragment, storage_read, general, false, false, storage_image, storage_buffer, true},
    {"storage_write_fragment", fragment, storage_write, general, true, false, storage_image, storage_buffer, false},
    {"storage_read_write_fragment", fragment, storage_read | storage_write, general, true, false, storage_image,
     storage_buffer, true},
    {"storage_read_compute", compute, storage_read, general, false, false, storage_image, storage_buffer, true},
    {"storage_write_compute", compute, storage_write, general, true, false, storage_image, storage_buffer, false},
    {"storage_read_write_compute", compute, storage_read | storage_write, general, true, false, storage_image,
     storage_buffer, true},
    {"uniform_read", vertex | fragment, VK_ACCESS_2_UNIFORM_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, false, false, 0,
     VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true},
    {"uniform_read_compute", compute, VK_ACCESS_2_UNIFORM_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, false, false, 0,
     VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true},
    {"vertex_input", VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT,
     VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, false, false, 0,
     VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT, true},
    {"indirect_read", VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT,
     VK_IMAGE_LAYOUT_UNDEFINED, false, false, 0, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, true},
    {"transfer_src", VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, false, false, VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
     VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true},
    {"transfer_dst", VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, true, false, VK_IMAGE_USAGE_TRANSFER_DST_BIT,
     VK_BUFFER_USAGE_TRANSFER_DST_BIT, false},
    // The next two describe who takes a resource after the graph: exports only.
    {"host_read", VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT, general, false, false, 0, 0, true},
    {"present", VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, false, false, 0, 0, true},
    // Declared through PassBuilder::access(); Use::info() gives its own row.
    {"custom", VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED, false, false, 0, 0, true},
}};
static_assert(table.size() == static_cast<std::size_t>(Usage::custom) + 1);

}  // namespace

const UsageInfo& usage_info(Usage usage) { return table[static_cast<std::size_t>(usage)]; }

ResourceState state_after(Usage usage) {
    const UsageInfo& info = usage_info(usage);
    return {info.stages, info.access, info.layout};
}

VkDescriptorType descriptor_type(const UsageInfo& info, bool is_image, bool with_sampler) {
    if (info.access & VK_ACCESS_2_UNIFORM_READ_BIT) return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    if (info.access & (VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT)) {
        return is_image ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    }
    if (is_image && (info.access & VK_ACCESS_2_SHADER_SAMPLED_READ_BIT)) {
        return with_sampler ? VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER : VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE;
    }
    return VK_DESCRIPTOR_TYPE_MAX_ENUM;
}

VkShaderStageFlags shader_stages(VkPipelineStageFlags2 stages) {
    VkShaderStageFlags result = 0;
    if (stages & VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT) result |= VK_SHADER_STAGE_VERTEX_BIT;
    if (stages & VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT) result |= VK_SHADER_STAGE_FRAGMENT_BIT;
    if (stages & VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT) result |= VK_SHADER_STAGE_COMPUTE_BIT;
    return result;
}

bool is_depth_format(VkFormat format) {
    switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT: return true;
    default: return false;
    }
}

bool has_stencil(VkFormat format) {
    return format == VK_FORMAT_D16_UNORM_S8_UINT || format == VK_FORMAT_D24_UNORM_S8_UINT ||
           format == VK_FORMAT_D32_SFLOAT_S8_UINT || format == VK_FORMAT_S8_UINT;
}

VkImageAspectFlags aspect_of(VkFormat format) {
    if (!is_depth_format(format)) return VK_IMAGE_ASPECT_COLOR_BIT;
    return has_stencil(format) ? VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT
                               : VK_IMAGE_ASPECT_DEPTH_BIT;
}

std::uint32_t layer_count(const ImageDesc& desc) { return desc.type == ImageType::image_3d ? 1 : desc.array_layers; }

VkImageSubresourceRange resolve(const ImageDesc& desc, const Subresources& range) {
    const std::uint32_t layers = layer_count(desc);
    const std::uint32_t base_mip = std::min(range.base_mip, desc.mip_levels);
    const std::uint32_t base_layer = std::min(range.base_layer, layers);
    return {aspect_of(desc.format), base_mip,
            range.mip_count == all_remaining ? desc.mip_levels - base_mip : range.mip_count, base_layer,
            range.layer_count == all_remaining ? layers - base_layer : range.layer_count};
}

VkImageViewType view_type(const ImageDesc& desc, const Subresources& part) {
    if (desc.type == ImageType::image_3d) return VK_IMAGE_VIEW_TYPE_3D;
    const VkImageSubresourceRange range = resolve(desc, part);
    const bool all_layers = range.baseArrayLayer == 0 && range.layerCount == desc.array_layers;
    if (desc.type == ImageType::cube && all_layers) {
        return desc.array_layers == 6 ? VK_IMAGE_VIEW_TYPE_CUBE : VK_IMAGE_VIEW_TYPE_CUBE_ARRAY;
    }
    if (desc.type == ImageType::image_2d_array && all_layers) return VK_IMAGE_VIEW_TYPE_2D_ARRAY;
    return range.layerCount == 1 ? VK_IMAGE_VIEW_TYPE_2D : VK_IMAGE_VIEW_TYPE_2D_ARRAY;
}

}  // namespace xilight::graph
