// What the frame's features make their pipelines with: the shaders' code,
// a set that owns what it creates, and the builders of graphics and compute
// pipelines. A pass's set 0 layout is the one the graph derives from the uses
// the pass declared, so a pipeline always matches its pass's descriptor set.
#pragma once

#include "gpu/shader.hpp"
#include "render/scene_buffers.hpp"
#include "render/settings.hpp"
#include "spirv/variants.h"
#include "xilight/graph/graph.hpp"

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <string>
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

// SPIR-V of the frame's shaders, one module per line of shaders/variants.txt.
// built_in() is what shaders/ compiled to at build time; the viewer swaps in
// code it recompiled from edited sources.
struct ShaderCode {
    std::array<std::vector<std::uint32_t>, shaders::variant_count> modules;

    const std::vector<std::uint32_t>& operator[](shaders::Variant v) const { return modules[std::size_t(v)]; }
    std::vector<std::uint32_t>& operator[](shaders::Variant v) { return modules[std::size_t(v)]; }
    static const ShaderCode& built_in();
    bool operator==(const ShaderCode&) const = default;
};

struct GraphicsDesc {
    VkPipelineLayout layout;
    VkShaderModule vertex;
    VkShaderModule fragment;  // null: depth only
    bool colour;              // colour attachments (radiance_format), as many as `colours`
    bool specular;
    VkCullModeFlags cull;  // ignored when cull_is_dynamic
    bool cull_is_dynamic;
    VkCompareOp depth_compare;  // GREATER for the shadow maps: the light's depth is reversed
    std::uint32_t colours = 1;
    bool scene_vertices = true;  // the scene's vertex buffer; else the shader makes its vertices
    bool depth_write = true;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;  // the attachments' (the camera's passes: RenderSettings::msaa)
    bool blend = false;  // alpha blending over what is drawn (glTF BLEND)
    // Bit k: the vertex shader reads attribute location k (0: forward.vert's
    // six with a fragment stage, else the position only).
    std::uint32_t attributes = 0;
    bool textures = false;       // some material has a texture
    bool vertex_colors = false;  // some vertex is not white
    bool depth_attachment = true;  // false: colour only, no depth test (a full-screen pass)
};

// The pipelines and layouts a feature made, destroyed together with it.
class PipelineSet {
public:
    explicit PipelineSet(VkDevice device) : device_(device) {}
    ~PipelineSet();
    PipelineSet(const PipelineSet&) = delete;
    PipelineSet& operator=(const PipelineSet&) = delete;

    // `pass`'s set 0 layout from its declared uses, and a pipeline layout of
    // it followed by `more_sets`; no pipeline yet.
    PassPipeline layouts(const graph::Graph& frame, graph::PassHandle pass,
                         const std::vector<VkDescriptorSetLayout>& more_sets = {}, VkShaderStageFlags push_stages = 0,
                         std::uint32_t push_bytes = 0);
    VkPipelineLayout layout(const std::vector<VkDescriptorSetLayout>& sets, VkShaderStageFlags push_stages,
                            std::uint32_t push_bytes, const char* name);
    VkPipeline graphics(const GraphicsDesc& desc);
    VkPipeline compute(VkPipelineLayout layout, const ShaderCode& code, shaders::Variant variant);
    // A shader module of the variant, named after its line in shaders/variants.txt.
    gpu::ShaderModule module(const ShaderCode& code, shaders::Variant variant) const;

private:
    VkDevice device_;
    std::vector<VkPipeline> pipelines_;
    std::vector<VkPipelineLayout> layouts_;
    std::vector<VkDescriptorSetLayout> set_layouts_;
};

// What decides a frame's pipelines: the shaders' code, the settings and
// scene flags they are built for, and every pass's name and set layout. Two
// frames with the same key can share their features' pipelines (a scene in a
// new pose).
std::string pipeline_key(const graph::Graph& frame, const RenderSettings& settings, const SceneBuffers& buffers,
                         const ShaderCode& code);

}  // namespace xilight::render
