#include "render/pipelines.hpp"

#include "gpu/layouts.hpp"
#include "gpu/shader.hpp"
#include "render/scene_buffers.hpp"
#include "scene/scene.hpp"
#include "spirv/combine_comp.h"
#include "spirv/forward_frag_hard.h"
#include "spirv/forward_frag_phong.h"
#include "spirv/forward_frag_seed.h"
#include "spirv/forward_vert.h"
#include "spirv/shadow_vert.h"

#include <vector>

namespace xilight::render {
namespace {

using gpu::check;

template <std::size_t N>
std::vector<std::uint32_t> words(const std::uint32_t (&code)[N]) {
    return {code, code + N};
}

struct GraphicsDesc {
    VkPipelineLayout layout;
    VkShaderModule vertex;
    VkShaderModule fragment;  // null: depth only
    bool colour;
    bool specular;
    VkCullModeFlags cull;  // ignored when cull_is_dynamic
    bool cull_is_dynamic;
    VkCompareOp depth_compare;  // GREATER for the shadow maps: the light's depth is reversed
};

VkPipeline make_graphics(VkDevice device, const GraphicsDesc& d) {
    const VkBool32 specular = d.specular;
    const VkSpecializationMapEntry entry{0, 0, sizeof(VkBool32)};
    const VkSpecializationInfo spec{1, &entry, sizeof(VkBool32), &specular};
    std::vector<VkPipelineShaderStageCreateInfo> stages = {
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_VERTEX_BIT,
         .module = d.vertex, .pName = "main"}};
    if (d.fragment) {
        stages.push_back({.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                          .stage = VK_SHADER_STAGE_FRAGMENT_BIT, .module = d.fragment, .pName = "main",
                          .pSpecializationInfo = &spec});
    }
    const VkVertexInputBindingDescription binding{0, sizeof(scene::Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    const VkVertexInputAttributeDescription attributes[] = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, normal)}};
    const VkPipelineVertexInputStateCreateInfo vertex_input{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO,
        .vertexBindingDescriptionCount = 1, .pVertexBindingDescriptions = &binding,
        .vertexAttributeDescriptionCount = d.fragment ? 2u : 1u, .pVertexAttributeDescriptions = attributes};
    const VkPipelineInputAssemblyStateCreateInfo assembly{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
        .topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST};
    const VkPipelineViewportStateCreateInfo viewport{.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
                                                     .viewportCount = 1, .scissorCount = 1};
    // glTF's front faces are counter-clockwise. The projections flip y for
    // Vulkan's downward framebuffer y, which Vulkan's own winding rule (its
    // area sign is taken in that flipped space) already accounts for.
    const VkPipelineRasterizationStateCreateInfo raster{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
        .polygonMode = VK_POLYGON_MODE_FILL, .cullMode = d.cull, .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
        .depthBiasEnable = d.colour ? VK_TRUE : VK_FALSE, .lineWidth = 1.0f};
    const VkPipelineMultisampleStateCreateInfo multisample{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
        .rasterizationSamples = VK_SAMPLE_COUNT_1_BIT};
    const VkPipelineDepthStencilStateCreateInfo depth{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
        .depthTestEnable = VK_TRUE, .depthWriteEnable = VK_TRUE, .depthCompareOp = d.depth_compare};
    const VkPipelineColorBlendAttachmentState blend{.colorWriteMask = 0xF};
    const VkPipelineColorBlendStateCreateInfo colour{.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
                                                     .attachmentCount = d.colour ? 1u : 0u,
                                                     .pAttachments = &blend};
    std::vector<VkDynamicState> dynamic = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    if (d.cull_is_dynamic) dynamic.push_back(VK_DYNAMIC_STATE_CULL_MODE);
    if (d.colour) dynamic.push_back(VK_DYNAMIC_STATE_DEPTH_BIAS);
    const VkPipelineDynamicStateCreateInfo dynamic_state{.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
                                                         .dynamicStateCount = static_cast<std::uint32_t>(dynamic.size()),
                                                         .pDynamicStates = dynamic.data()};
    const VkFormat colour_format = radiance_format;
    const VkPipelineRenderingCreateInfo rendering{.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
                                                  .colorAttachmentCount = d.colour ? 1u : 0u,
                                                  .pColorAttachmentFormats = &colour_format,
                                                  .depthAttachmentFormat = depth_format};
    const VkGraphicsPipelineCreateInfo info{.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                            .pNext = &rendering,
                                            .stageCount = static_cast<std::uint32_t>(stages.size()),
                                            .pStages = stages.data(),
                                            .pVertexInputState = &vertex_input,
                                            .pInputAssemblyState = &assembly,
                                            .pViewportState = &viewport,
                                            .pRasterizationState = &raster,
                                            .pMultisampleState = &multisample,
                                            .pDepthStencilState = &depth,
                                            .pColorBlendState = &colour,
                                            .pDynamicState = &dynamic_state,
                                            .layout = d.layout};
    VkPipeline pipeline = VK_NULL_HANDLE;
    check(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline), "creating a graphics pipeline");
    return pipeline;
}

}  // namespace

const ShaderCode& ShaderCode::built_in() {
    // The generated arrays live in the global namespace; the members share their names.
    static const ShaderCode code{words(::forward_vert),
                                 {words(::forward_frag_phong), words(::forward_frag_hard), words(::forward_frag_seed)},
                                 words(::shadow_vert),
                                 words(::combine_comp)};
    return code;
}

Pipelines::Pipelines(const gpu::Context& context, Technique technique, bool has_specular, const ShaderCode& code)
    : device_(context.device()) {
    const VkShaderStageFlags graphics = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    const VkDescriptorType ubo = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    try {
        std::vector<VkDescriptorType> forward_bindings = {ubo};
        if (technique != Technique::phong) forward_bindings.push_back(sampled);
        if (technique == Technique::seed) forward_bindings.push_back(VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
        forward.set_layout = gpu::create_set_layout(device_, forward_bindings, graphics, "forward");
        forward.layout = gpu::create_pipeline_layout(device_, forward.set_layout, VK_SHADER_STAGE_FRAGMENT_BIT,
                                                     sizeof(MaterialConstants), "forward");
        const gpu::ShaderModule vert(device_, code.forward_vert, "forward.vert");
        const gpu::ShaderModule frag(device_, code.forward_frag[static_cast<int>(technique)], "forward.frag");
        forward.pipeline = make_graphics(device_, {forward.layout, vert.handle(), frag.handle(), true, has_specular,
                                                   VK_CULL_MODE_NONE, true, VK_COMPARE_OP_LESS});
        if (technique == Technique::phong) return;

        shadow.set_layout = gpu::create_set_layout(device_, {ubo}, VK_SHADER_STAGE_VERTEX_BIT, "shadow");
        shadow.layout = gpu::create_pipeline_layout(device_, shadow.set_layout, 0, 0, "shadow");
        const gpu::ShaderModule shadow_vert_module(device_, code.shadow_vert, "shadow.vert");
        shadow.pipeline = make_graphics(device_, {shadow.layout, shadow_vert_module.handle(), VK_NULL_HANDLE, false,
                                                  false, VK_CULL_MODE_NONE, true, VK_COMPARE_OP_GREATER});

        combine.set_layout = gpu::create_set_layout(device_, {ubo, sampled, sampled, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                                                    VK_SHADER_STAGE_COMPUTE_BIT, "combine");
        combine.layout = gpu::create_pipeline_layout(device_, combine.set_layout, 0, 0, "combine");
        const gpu::ShaderModule comp(device_, code.combine_comp, "combine.comp");
        const VkComputePipelineCreateInfo info{
            .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
            .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                      .module = comp.handle(), .pName = "main"},
            .layout = combine.layout};
        check(vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &info, nullptr, &combine.pipeline),
              "creating the combine pipeline");

        const VkSamplerCreateInfo sampler{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                                          .magFilter = VK_FILTER_NEAREST, .minFilter = VK_FILTER_NEAREST,
                                          .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                          .addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                          .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                          .addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE};
        check(vkCreateSampler(device_, &sampler, nullptr, &nearest), "creating the shadow sampler");
    } catch (...) {
        destroy();
        throw;
    }
}

void Pipelines::release(PassPipeline& p) {
    if (p.pipeline) vkDestroyPipeline(device_, p.pipeline, nullptr);
    if (p.layout) vkDestroyPipelineLayout(device_, p.layout, nullptr);
    if (p.set_layout) vkDestroyDescriptorSetLayout(device_, p.set_layout, nullptr);
    p = {};
}

Pipelines::~Pipelines() { destroy(); }

void Pipelines::destroy() {
    release(forward);
    release(shadow);
    release(combine);
    if (nearest) vkDestroySampler(device_, nearest, nullptr);
    nearest = VK_NULL_HANDLE;
}

}  // namespace xilight::render
