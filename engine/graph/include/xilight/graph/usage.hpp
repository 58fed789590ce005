// The one vocabulary in which passes declare how they touch a resource, and
// the one table that maps each usage to its Vulkan synchronization state.
#pragma once

#include <vulkan/vulkan.h>

#include <string_view>

namespace xilight::graph {

enum class Usage {
    color_attachment,     // written as a colour attachment
    depth_attachment,     // depth test and depth write
    depth_read,           // depth test only (read-only depth attachment)
    sampled_fragment,     // sampled image / read in a fragment shader
    sampled_compute,      // sampled image in a compute shader
    storage_read_compute,
    storage_write_compute,
    storage_read_write_compute,
    storage_read_fragment,  // storage buffer/image read in a fragment shader
    uniform_read,           // uniform buffer read by vertex and fragment shaders
    vertex_input,           // vertex or index buffer
    transfer_src,
    transfer_dst,
    host_read,              // read by the host after the graph (readback buffers)
    present,                // handed to vkQueuePresentKHR after the graph
};

// What a usage means to Vulkan. `layout` is ignored for buffers.
struct UsageInfo {
    std::string_view name;
    VkPipelineStageFlags2 stages;
    VkAccessFlags2 access;
    VkImageLayout layout;
    bool writes;                    // the usage makes a new version of the resource
    bool attachment;                // bound through vkCmdBeginRendering
    VkImageUsageFlags image_usage;  // 0: not valid for images
    VkBufferUsageFlags buffer_usage;  // 0: not valid for buffers
};

const UsageInfo& usage_info(Usage usage);

// The synchronization state a resource is in: stages and accesses that last
// touched it and its image layout. Imports and exports are described with it.
struct ResourceState {
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
};

// The state a resource is in right after `usage`.
ResourceState state_after(Usage usage);

}  // namespace xilight::graph
