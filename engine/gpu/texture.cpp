#include "gpu/texture.hpp"

#include "gpu/buffer.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <utility>

namespace xilight::gpu {
namespace {

// Debug names show in validation messages and capture tools (only with
// VK_EXT_debug_utils, as the render graph names its own objects).
void name_object(const Context& context, VkObjectType type, std::uint64_t handle, const std::string& name) {
    if (!context.graph_device().debug_utils) return;
    const auto set = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(context.instance(), "vkSetDebugUtilsObjectNameEXT"));
    if (!set) return;
    const VkDebugUtilsObjectNameInfoEXT info{.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT,
                                             .objectType = type,
                                             .objectHandle = handle,
                                             .pObjectName = name.c_str()};
    set(context.device(), &info);
}

std::string size_text(std::uint32_t width, std::uint32_t height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

VkImageMemoryBarrier2 level_barrier(VkImage image, std::uint32_t first_level, std::uint32_t levels,
                                    VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access, VkImageLayout old_layout,
                                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access, VkImageLayout new_layout) {
    return {.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
            .srcStageMask = src_stage,
            .srcAccessMask = src_access,
            .dstStageMask = dst_stage,
            .dstAccessMask = dst_access,
            .oldLayout = old_layout,
            .newLayout = new_layout,
            .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
            .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
            .image = image,
            .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, first_level, levels, 0, 1}};
}

void barriers(VkCommandBuffer cmd, std::span<const VkImageMemoryBarrier2> list) {
    const VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                                      .imageMemoryBarrierCount = static_cast<std::uint32_t>(list.size()),
                                      .pImageMemoryBarriers = list.data()};
    vkCmdPipelineBarrier2(cmd, &dependency);
}

std::int32_t level_size(std::uint32_t size, std::uint32_t level) {
    return static_cast<std::int32_t>(std::max(1u, size >> level));
}

// Copies the staged pixels into level 0, then blits each level from the one
// above it, and leaves every level in SHADER_READ_ONLY_OPTIMAL.
void record_upload(VkCommandBuffer cmd, VkImage image, VkBuffer staging, VkExtent2D extent, std::uint32_t levels) {
    constexpr VkPipelineStageFlags2 copy = VK_PIPELINE_STAGE_2_COPY_BIT;
    constexpr VkPipelineStageFlags2 blit = VK_PIPELINE_STAGE_2_BLIT_BIT;
    constexpr VkAccessFlags2 write = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    constexpr VkAccessFlags2 read = VK_ACCESS_2_TRANSFER_READ_BIT;
    constexpr VkImageLayout dst = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    constexpr VkImageLayout src = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;

    const VkImageMemoryBarrier2 to_dst =
        level_barrier(image, 0, levels, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED,
                      copy | blit, write, dst);
    barriers(cmd, {&to_dst, 1});
    const VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                   .imageExtent = {extent.width, extent.height, 1}};
    vkCmdCopyBufferToImage(cmd, staging, image, dst, 1, &region);

    for (std::uint32_t level = 1; level < levels; ++level) {
        // The level above, just written by the copy or the previous blit, becomes the source.
        const VkImageMemoryBarrier2 to_src =
            level_barrier(image, level - 1, 1, level == 1 ? copy : blit, write, dst, blit, read, src);
        barriers(cmd, {&to_src, 1});
        const VkImageBlit region_blit{
            .srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, 1},
            .srcOffsets = {{0, 0, 0}, {level_size(extent.width, level - 1), level_size(extent.height, level - 1), 1}},
            .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1},
            .dstOffsets = {{0, 0, 0}, {level_size(extent.width, level), level_size(extent.height, level), 1}}};
        vkCmdBlitImage(cmd, image, src, image, dst, 1, &region_blit, VK_FILTER_LINEAR);
    }

    // Every later command may sample it: the second scope is all commands
    // after this barrier in submission order, later submissions included.
    constexpr VkPipelineStageFlags2 any = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    constexpr VkAccessFlags2 sampled = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
    constexpr VkImageLayout shader = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    const VkImageMemoryBarrier2 last =
        level_barrier(image, levels - 1, 1, levels == 1 ? copy : blit, write, dst, any, sampled, shader);
    if (levels == 1) {
        barriers(cmd, {&last, 1});
    } else {
        // The sources were last read by the blits; their writes were made
        // available by the barriers before those blits.
        const VkImageMemoryBarrier2 final_barriers[] = {
            level_barrier(image, 0, levels - 1, blit, VK_ACCESS_2_NONE, src, any, sampled, shader), last};
        barriers(cmd, final_barriers);
    }
}

}  // namespace

Texture::Texture(const Context& context, const TexturePixels& pixels, bool srgb, const std::string& name)
    : format_(srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM),
      extent_{pixels.width, pixels.height} {
    const std::string size = size_text(pixels.width, pixels.height);
    if (pixels.width == 0 || pixels.height == 0) {
        throw std::runtime_error("texture '" + name + "' has no pixels (" + size + ")");
    }
    const std::uint32_t largest = context.max_image_dimension();
    if (pixels.width > largest || pixels.height > largest) {
        throw std::runtime_error("texture '" + name + "' is " + size + ", beyond the largest 2D image " +
                                 context.device_name() + " makes (" + std::to_string(largest) + " texels a side)");
    }
    const VkDeviceSize bytes = VkDeviceSize{pixels.width} * pixels.height * 4;
    if (pixels.rgba.size() != bytes) {
        throw std::runtime_error("texture '" + name + "' has " + std::to_string(pixels.rgba.size()) +
                                 " bytes of pixels where " + size + " RGBA needs " + std::to_string(bytes));
    }

    VkFormatProperties properties;
    vkGetPhysicalDeviceFormatProperties(context.physical_device(), format_, &properties);
    const VkFormatFeatureFlags features = properties.optimalTilingFeatures;
    constexpr VkFormatFeatureFlags upload = VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
    constexpr VkFormatFeatureFlags mipmaps = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                             VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
    if ((features & upload) != upload) {
        throw std::runtime_error("texture '" + name + "': " + context.device_name() + " cannot sample or upload " +
                                 (srgb ? "R8G8B8A8_SRGB" : "R8G8B8A8_UNORM") + " images");
    }
    // Level count floor(log2(max(w, h))) + 1, or level 0 alone where blits cannot filter.
    mip_levels_ = (features & mipmaps) == mipmaps ? std::bit_width(std::max(pixels.width, pixels.height)) : 1u;

    image_.emplace(context, format_, extent_,
                   VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                   ("texture " + name).c_str(), mip_levels_);
    name_object(context, VK_OBJECT_TYPE_IMAGE, reinterpret_cast<std::uint64_t>(image_->handle()), "texture " + name);
    name_object(context, VK_OBJECT_TYPE_IMAGE_VIEW, reinterpret_cast<std::uint64_t>(image_->view()), "texture " + name);

    Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, ("staging of texture " + name).c_str());
    staging.upload(pixels.rgba);  // host writes before the submission are visible to it
    context.submit_and_wait(
        [&](VkCommandBuffer cmd) { record_upload(cmd, image_->handle(), staging.handle(), extent_, mip_levels_); });
}

}  // namespace xilight::gpu
