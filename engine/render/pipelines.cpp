#include "render/pipelines.hpp"

#include "gpu/context.hpp"
#include "gpu/layouts.hpp"
#include "scene/scene.hpp"
#include "spirv/built_in.h"
#include "spirv/variant_sources.h"

#include <array>
#include <string>
#include <vector>

namespace xilight::render {
namespace {

using gpu::check;

VkPipeline make_graphics(VkDevice device, const GraphicsDesc& d) {
    // forward.frag's and material.glsl's specialization constants, in constant_id order.
    const std::array<VkBool32, 3> constants{d.specular, d.textures, d.vertex_colors};
    const std::array<VkSpecializationMapEntry, 3> entries{{{0, 0, sizeof(VkBool32)},
                                                           {1, sizeof(VkBool32), sizeof(VkBool32)},
                                                           {2, 2 * sizeof(VkBool32), sizeof(VkBool32)}}};
    const VkSpecializationInfo spec{std::uint32_t(entries.size()), entries.data(), sizeof(constants), constants.data()};
    std::vector<VkPipelineShaderStageCreateInfo> stages = {
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_VERTEX_BIT,
         .module = d.vertex, .pName = "main"}};
    if (d.fragment) {
        stages.push_back({.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                          .stage = VK_SHADER_STAGE_FRAGMENT_BIT, .module = d.fragment, .pName = "main",
                          .pSpecializationInfo = &spec});
    }
    const VkVertexInputBindingDescription binding{0, sizeof(scene::Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    // forward.vert's inputs; the depth-only passes read the position only.
    const VkVertexInputAttributeDescription attributes[] = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, normal)},
        {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv0)},
        {3, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv1)},
        {4, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, color)},
        {5, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, tangent)}};
    const std::uint32_t read = d.attributes ? d.attributes : d.fragment ? 0x3Fu : 0x1u;
    std::vector<VkVertexInputAttributeDescription> used;
    for (const VkVertexInputAttributeDescription& a : attributes) {
        if (read & (1u << a.location)) used.push_back(a);
    }
    const VkPipelineVertexInputStateCreateInfo vertex_input{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO,
        .vertexBindingDescriptionCount = d.scene_vertices ? 1u : 0u, .pVertexBindingDescriptions = &binding,
        .vertexAttributeDescriptionCount = d.scene_vertices ? static_cast<std::uint32_t>(used.size()) : 0u,
        .pVertexAttributeDescriptions = used.data()};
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
        .rasterizationSamples = d.samples};
    const VkPipelineDepthStencilStateCreateInfo depth{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
        .depthTestEnable = d.depth_attachment ? VK_TRUE : VK_FALSE,
        .depthWriteEnable = d.depth_attachment && d.depth_write ? VK_TRUE : VK_FALSE,
        .depthCompareOp = d.depth_compare};
    const std::uint32_t colours = d.colour ? d.colours : 0u;
    // Blending keeps the radiance's alpha (1) and mixes colour by the fragment's alpha.
    const VkPipelineColorBlendAttachmentState blending{
        .blendEnable = VK_TRUE, .srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA,
        .dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA, .colorBlendOp = VK_BLEND_OP_ADD,
        .srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO, .dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE,
        .alphaBlendOp = VK_BLEND_OP_ADD, .colorWriteMask = 0xF};
    const std::vector<VkPipelineColorBlendAttachmentState> blend(
        colours, d.blend ? blending : VkPipelineColorBlendAttachmentState{.colorWriteMask = 0xF});
    const VkPipelineColorBlendStateCreateInfo colour{.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
                                                     .attachmentCount = colours,
                                                     .pAttachments = blend.data()};
    std::vector<VkDynamicState> dynamic = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    if (d.cull_is_dynamic) dynamic.push_back(VK_DYNAMIC_STATE_CULL_MODE);
    if (d.colour) dynamic.push_back(VK_DYNAMIC_STATE_DEPTH_BIAS);
    const VkPipelineDynamicStateCreateInfo dynamic_state{.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
                                                         .dynamicStateCount = static_cast<std::uint32_t>(dynamic.size()),
                                                         .pDynamicStates = dynamic.data()};
    const std::vector<VkFormat> colour_formats(colours, radiance_format);
    const VkPipelineRenderingCreateInfo rendering{.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
                                                  .colorAttachmentCount = colours,
                                                  .pColorAttachmentFormats = colour_formats.data(),
                                                  .depthAttachmentFormat = d.depth_attachment ? depth_format : VK_FORMAT_UNDEFINED};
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

PipelineSet::~PipelineSet() {
    for (VkPipeline p : pipelines_) vkDestroyPipeline(device_, p, nullptr);
    for (VkPipelineLayout l : layouts_) vkDestroyPipelineLayout(device_, l, nullptr);
    for (VkDescriptorSetLayout l : set_layouts_) vkDestroyDescriptorSetLayout(device_, l, nullptr);
}

PassPipeline PipelineSet::layouts(const graph::Graph& frame, graph::PassHandle pass,
                                  const std::vector<VkDescriptorSetLayout>& more_sets, VkShaderStageFlags push_stages,
                                  std::uint32_t push_bytes) {
    const char* name = frame.passes()[pass.index].name.c_str();
    PassPipeline p;
    set_layouts_.reserve(set_layouts_.size() + 1);  // so that a made layout is always kept
    p.set_layout = set_layouts_.emplace_back(gpu::create_set_layout(device_, frame.set_layout_bindings(pass), name));
    std::vector<VkDescriptorSetLayout> sets{p.set_layout};
    sets.insert(sets.end(), more_sets.begin(), more_sets.end());
    p.layout = layout(sets, push_stages, push_bytes, name);
    return p;
}

VkPipelineLayout PipelineSet::layout(const std::vector<VkDescriptorSetLayout>& sets, VkShaderStageFlags push_stages,
                                     std::uint32_t push_bytes, const char* name) {
    layouts_.reserve(layouts_.size() + 1);
    return layouts_.emplace_back(gpu::create_pipeline_layout(device_, sets, push_stages, push_bytes, name));
}

VkPipeline PipelineSet::graphics(const GraphicsDesc& desc) {
    pipelines_.reserve(pipelines_.size() + 1);  // so that a made pipeline is always kept
    return pipelines_.emplace_back(make_graphics(device_, desc));
}

gpu::ShaderModule PipelineSet::module(const ShaderCode& code, shaders::Variant v) const {
    return gpu::ShaderModule(device_, code[v], shaders::variant_sources[std::size_t(v)].symbol);
}

VkPipeline PipelineSet::compute(VkPipelineLayout layout, const ShaderCode& code, shaders::Variant v) {
    const gpu::ShaderModule shader = module(code, v);
    const char* name = shaders::variant_sources[std::size_t(v)].symbol;
    const VkComputePipelineCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
        .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                  .module = shader.handle(), .pName = "main"},
        .layout = layout};
    VkPipeline pipeline = VK_NULL_HANDLE;
    const std::string what = std::string("creating the ") + name + " pipeline";
    pipelines_.reserve(pipelines_.size() + 1);
    check(vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline), what.c_str());
    return pipelines_.emplace_back(pipeline);
}

std::string pipeline_key(const graph::Graph& frame, const RenderSettings& settings, const SceneBuffers& buffers,
                         const ShaderCode& code) {
    std::string key;
    auto add = [&key](std::uint64_t value) { key += std::to_string(value) + ","; };
    std::uint64_t hash = 1469598103934665603ull;  // FNV-1a over every word of SPIR-V
    auto hash_words = [&hash](const std::vector<std::uint32_t>& words) {
        for (std::uint32_t w : words) hash = (hash ^ w) * 1099511628211ull;
        hash = (hash ^ words.size()) * 1099511628211ull;
    };
    for (const std::vector<std::uint32_t>& words : code.modules) hash_words(words);
    add(hash);
    add(std::uint64_t(settings.technique));
    add(settings.msaa);
    for (bool flag : {buffers.has_specular, buffers.has_blend, buffers.has_mask, buffers.has_textures,
                      buffers.has_vertex_colors}) {
        add(flag);
    }
    for (std::uint32_t p = 0; p < frame.passes().size(); ++p) {
        key += frame.passes()[p].name + ":";
        for (const VkDescriptorSetLayoutBinding& b : frame.set_layout_bindings(graph::PassHandle{p, frame.id()})) {
            add(b.binding);
            add(std::uint64_t(b.descriptorType));
            add(b.descriptorCount);
            add(b.stageFlags);
        }
        key += ";";
    }
    return key;
}

const ShaderCode& ShaderCode::built_in() {
    static const ShaderCode code = [] {
        ShaderCode built;
        for (std::size_t i = 0; i < shaders::variant_count; ++i) {
            const shaders::BuiltInWords& w = shaders::built_in_words[i];
            built.modules[i].assign(w.words, w.words + w.count);
        }
        return built;
    }();
    return code;
}

}  // namespace xilight::render
