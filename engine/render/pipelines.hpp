// Descriptor layouts and pipelines of the frame's passes. Only what the
// technique uses is created: phong has no shadow pipelines at all.
#pragma once

#include "gpu/context.hpp"
#include "render/settings.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace xilight::render {

inline constexpr VkFormat radiance_format = VK_FORMAT_R32G32B32A32_SFLOAT;  // linear radiance, exact in EXR
inline constexpr VkFormat depth_format = VK_FORMAT_D32_SFLOAT;
inline constexpr VkFormat combined_shadow_format = VK_FORMAT_R32G32_SFLOAT;  // test depth, thickness

struct PassPipeline {
    VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
};

// SPIR-V of the frame's shaders. built_in() is what shaders/ compiled to at
// build time; the viewer swaps in code it recompiled from edited sources.
struct ShaderCode {
    std::vector<std::uint32_t> forward_vert;
    std::vector<std::uint32_t> forward_frag[3];  // indexed by Technique: TECHNIQUE=0, 1, 2
    std::vector<std::uint32_t> shadow_vert;
    std::vector<std::uint32_t> combine_comp;

    static const ShaderCode& built_in();
    bool operator==(const ShaderCode&) const = default;
};

class Pipelines {
public:
    Pipelines(const gpu::Context& context, Technique technique, bool has_specular, const ShaderCode& code);
    ~Pipelines();
    Pipelines(const Pipelines&) = delete;
    Pipelines& operator=(const Pipelines&) = delete;

    PassPipeline forward;  // set 0: frame uniforms [, combined shadow [, hemisphere]]
    PassPipeline shadow;   // set 0: frame uniforms; cull mode is dynamic
    PassPipeline combine;  // set 0: frame uniforms, both depth maps, the combined texture
    VkSampler nearest = VK_NULL_HANDLE;  // for texelFetch of the shadow textures

private:
    void release(PassPipeline& p);
    void destroy();
    VkDevice device_;
};

}  // namespace xilight::render
