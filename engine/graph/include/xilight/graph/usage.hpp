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
    resolve_attachment,   // written by the multisample resolve of a colour attachment
    sampled_vertex,       // sampled image read in a vertex shader
    sampled_fragment,     // sampled image read in a fragment shader
    sampled_compute,      // sampled image in a compute shader
    storage_read_vertex,  // storage buffer/image read in a vertex shader
    storage_read_fragment,
    storage_write_fragment,
    storage_read_write_fragment,
    storage_read_compute,
    storage_write_compute,
    storage_read_write_compute,
    uniform_read,           // uniform buffer read by vertex and fragment shaders
    uniform_read_compute,   // uniform buffer read by a compute shader
    vertex_input,           // vertex or index buffer
    indirect_read,          // indirect draw or dispatch arguments
    transfer_src,
    transfer_dst,
    host_read,              // read by the host after the graph (readback buffers)
    present,                // handed to vkQueuePresentKHR after the graph
    custom,                 // a use declared with its own UsageInfo (PassBuilder::access)
};

// What a usage means to Vulkan. `layout` is ignored for buffers. Build one
// for PassBuilder::access() when no named usage fits.
struct UsageInfo {
    std::string_view name;
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    bool writes = false;                // the usage makes a new version of the resource
    bool attachment = false;            // bound through vkCmdBeginRendering (named usages only)
    VkImageUsageFlags image_usage = 0;  // 0: not valid for images
    VkBufferUsageFlags buffer_usage = 0;  // 0: not valid for buffers
    bool reads = true;                  // a write that also reads the old contents (read-write storage)
};

const UsageInfo& usage_info(Usage usage);

// The descriptor a use is bound through, when it is bound through one
// (VK_DESCRIPTOR_TYPE_MAX_ENUM otherwise): sampled images are combined image
// samplers when a sampler comes with the binding, sampled images otherwise.
VkDescriptorType descriptor_type(const UsageInfo& info, bool is_image, bool with_sampler);
// The shader stages that can see a use with these pipeline stages.
VkShaderStageFlags shader_stages(VkPipelineStageFlags2 stages);

// The synchronization state a resource is in: stages and accesses that last
// touched it and its image layout. Imports and exports are described with it.
struct ResourceState {
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    friend bool operator==(const ResourceState&, const ResourceState&) = default;
};

// The state a resource is in right after `usage`.
ResourceState state_after(Usage usage);

}  // namespace xilight::graph
