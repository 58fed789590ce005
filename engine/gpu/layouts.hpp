// Descriptor-set and pipeline layouts of the simple shape every pipeline
// here uses: one set whose bindings are numbered 0, 1, 2... and at most one
// push-constant range.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace xilight::gpu {

VkDescriptorSetLayout create_set_layout(VkDevice device, const std::vector<VkDescriptorType>& bindings,
                                        VkShaderStageFlags stages, const char* name);

// push_bytes 0: no push constants.
VkPipelineLayout create_pipeline_layout(VkDevice device, VkDescriptorSetLayout set, VkShaderStageFlags push_stages,
                                        std::uint32_t push_bytes, const char* name);

}  // namespace xilight::gpu
