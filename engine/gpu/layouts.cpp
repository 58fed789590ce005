#include "gpu/layouts.hpp"

#include "gpu/context.hpp"

#include <string>
#include <vector>

namespace xilight::gpu {

VkDescriptorSetLayout create_set_layout(VkDevice device, const std::vector<VkDescriptorType>& bindings,
                                        VkShaderStageFlags stages, const char* name) {
    std::vector<VkDescriptorSetLayoutBinding> list;
    for (VkDescriptorType type : bindings) {
        list.push_back({static_cast<std::uint32_t>(list.size()), type, 1, stages, nullptr});
    }
    return create_set_layout(device, list, name);
}

VkDescriptorSetLayout create_set_layout(VkDevice device, const std::vector<VkDescriptorSetLayoutBinding>& list,
                                        const char* name) {
    const VkDescriptorSetLayoutCreateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                               .bindingCount = static_cast<std::uint32_t>(list.size()),
                                               .pBindings = list.data()};
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    const std::string what = std::string("creating the ") + name + " descriptor set layout";
    check(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout), what.c_str());
    return layout;
}

VkPipelineLayout create_pipeline_layout(VkDevice device, VkDescriptorSetLayout set, VkShaderStageFlags push_stages,
                                        std::uint32_t push_bytes, const char* name) {
    return create_pipeline_layout(device, std::vector<VkDescriptorSetLayout>{set}, push_stages, push_bytes, name);
}

VkPipelineLayout create_pipeline_layout(VkDevice device, const std::vector<VkDescriptorSetLayout>& sets,
                                        VkShaderStageFlags push_stages, std::uint32_t push_bytes, const char* name) {
    const VkPushConstantRange push{push_stages, 0, push_bytes};
    const VkPipelineLayoutCreateInfo info{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                          .setLayoutCount = static_cast<std::uint32_t>(sets.size()),
                                          .pSetLayouts = sets.data(),
                                          .pushConstantRangeCount = push_bytes ? 1u : 0u,
                                          .pPushConstantRanges = &push};
    VkPipelineLayout layout = VK_NULL_HANDLE;
    const std::string what = std::string("creating the ") + name + " pipeline layout";
    check(vkCreatePipelineLayout(device, &info, nullptr, &layout), what.c_str());
    return layout;
}

}  // namespace xilight::gpu
