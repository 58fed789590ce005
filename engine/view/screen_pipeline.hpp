// Pipelines of the viewer's own passes, which draw 2D onto the swapchain
// image with dynamic rendering: no depth, no culling, viewport and scissor dynamic.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <vector>

namespace xilight::view {

struct ScreenPipelineDesc {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    std::span<const std::uint32_t> vertex;
    std::span<const std::uint32_t> fragment;
    VkFormat color_format = VK_FORMAT_UNDEFINED;
    VkBool32 fragment_constant = VK_FALSE;  // the fragment shader's constant_id 0
    std::vector<VkVertexInputBindingDescription> bindings;
    std::vector<VkVertexInputAttributeDescription> attributes;
    bool alpha_blend = false;  // source over destination by source alpha
};

VkPipeline make_screen_pipeline(VkDevice device, const ScreenPipelineDesc& desc);

// A pipeline layout with one descriptor set and, when push_bytes > 0, a
// vertex-stage push constant range.

}  // namespace xilight::view
