// Shader modules from SPIR-V words (compiled from shaders/ at build time).
#pragma once

#include "gpu/context.hpp"

#include <cstdint>
#include <span>

namespace xilight::gpu {

class ShaderModule {
public:
    ShaderModule(VkDevice device, std::span<const std::uint32_t> spirv, const char* name);
    ~ShaderModule();
    ShaderModule(const ShaderModule&) = delete;
    ShaderModule& operator=(const ShaderModule&) = delete;
    VkShaderModule handle() const { return module_; }

private:
    VkDevice device_;
    VkShaderModule module_ = VK_NULL_HANDLE;
};

}  // namespace xilight::gpu
