#include "gpu/shader.hpp"

#include <string>

namespace xilight::gpu {

ShaderModule::ShaderModule(VkDevice device, std::span<const std::uint32_t> spirv, const char* name) : device_(device) {
    const VkShaderModuleCreateInfo info{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                        .codeSize = spirv.size_bytes(),
                                        .pCode = spirv.data()};
    const std::string what = std::string("creating shader module '") + name + "'";
    check(vkCreateShaderModule(device, &info, nullptr, &module_), what.c_str());
}

ShaderModule::~ShaderModule() { vkDestroyShaderModule(device_, module_, nullptr); }

}  // namespace xilight::gpu
