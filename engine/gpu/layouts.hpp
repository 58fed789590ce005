// Descriptor-set and pipeline layouts of the simple shape every pipeline
// here uses: a set from the bindings the render graph derived from a pass's
// declared uses (and, for the forward pass, its material's), and at most one
// push-constant range.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace xilight::gpu {

VkDescriptorSetLayout create_set_layout(VkDevice device, const std::vector<VkDescriptorSetLayoutBinding>& bindings,
                                        const char* name);

// One set numbered 0..n-1, every binding visible to `stages` (the viewer's own passes).
VkDescriptorSetLayout create_set_layout(VkDevice device, const std::vector<VkDescriptorType>& bindings,
                                        VkShaderStageFlags stages, const char* name);

// push_bytes 0: no push constants.
VkPipelineLayout create_pipeline_layout(VkDevice device, VkDescriptorSetLayout set, VkShaderStageFlags push_stages,
                                        std::uint32_t push_bytes, const char* name);
// Sets numbered in the order given (the forward pass: the graph's, then its material's).
VkPipelineLayout create_pipeline_layout(VkDevice device, const std::vector<VkDescriptorSetLayout>& sets,
                                        VkShaderStageFlags push_stages, std::uint32_t push_bytes, const char* name);

}  // namespace xilight::gpu
