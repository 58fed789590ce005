#include "device.hpp"

#include <cstdio>
#include <exception>
#include <utility>

namespace consumer {
namespace {

constexpr VkShaderStageFlags all_stages =
    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;

VkShaderModule module(VkDevice device, std::span<const std::uint32_t> spirv) {
    const VkShaderModuleCreateInfo info{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                        .codeSize = spirv.size_bytes(),
                                        .pCode = spirv.data()};
    VkShaderModule m = VK_NULL_HANDLE;
    check(vk.vkCreateShaderModule(device, &info, nullptr, &m), "creating a shader module");
    return m;
}

}  // namespace

Pipeline::Pipeline(VkDevice device, VkPipelineBindPoint point, VkDescriptorSetLayout set_layout)
    : device_(device), point_(point) {
    const VkPushConstantRange push{point == VK_PIPELINE_BIND_POINT_COMPUTE ? VK_SHADER_STAGE_COMPUTE_BIT
                                                                         : all_stages & ~VK_SHADER_STAGE_COMPUTE_BIT,
                                   0, sizeof(Params)};
    const VkPipelineLayoutCreateInfo info{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                          .setLayoutCount = set_layout ? 1u : 0u,
                                          .pSetLayouts = &set_layout,
                                          .pushConstantRangeCount = 1,
                                          .pPushConstantRanges = &push};
    check(vk.vkCreatePipelineLayout(device, &info, nullptr, &layout_), "creating a pipeline layout");
}

Pipeline Pipeline::compute(VkDevice device, std::span<const std::uint32_t> spirv, VkDescriptorSetLayout set_layout) {
    Pipeline p(device, VK_PIPELINE_BIND_POINT_COMPUTE, set_layout);
    const VkShaderModule shader = module(device, spirv);
    const VkComputePipelineCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
        .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                  .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                  .module = shader,
                  .pName = "main"},
        .layout = p.layout_};
    const VkResult result = vk.vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &p.pipeline_);
    vk.vkDestroyShaderModule(device, shader, nullptr);
    check(result, "creating a compute pipeline");
    return p;
}

Pipeline Pipeline::fullscreen(VkDevice device, std::span<const std::uint32_t> vertex,
                              std::span<const std::uint32_t> fragment, VkFormat format) {
    Pipeline p(device, VK_PIPELINE_BIND_POINT_GRAPHICS, VK_NULL_HANDLE);
    const VkShaderModule vs = module(device, vertex);
    const VkShaderModule fs = module(device, fragment);
    const VkPipelineShaderStageCreateInfo stages[] = {
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_VERTEX_BIT,
         .module = vs, .pName = "main"},
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
         .module = fs, .pName = "main"}};
    const VkPipelineVertexInputStateCreateInfo input{.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    const VkPipelineInputAssemblyStateCreateInfo assembly{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
        .topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST};
    const VkPipelineViewportStateCreateInfo viewport{.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
                                                     .viewportCount = 1,
                                                     .scissorCount = 1};
    const VkPipelineRasterizationStateCreateInfo raster{.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
                                                        .cullMode = VK_CULL_MODE_NONE,
                                                        .lineWidth = 1.0f};
    const VkPipelineMultisampleStateCreateInfo multisample{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
        .rasterizationSamples = VK_SAMPLE_COUNT_1_BIT};
    const VkPipelineColorBlendAttachmentState attachment{.colorWriteMask = 0xf};
    const VkPipelineColorBlendStateCreateInfo blend{.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
                                                    .attachmentCount = 1,
                                                    .pAttachments = &attachment};
    const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    const VkPipelineDynamicStateCreateInfo dynamic{.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
                                                   .dynamicStateCount = 2,
                                                   .pDynamicStates = dynamic_states};
    const VkPipelineRenderingCreateInfo rendering{.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
                                                  .colorAttachmentCount = 1,
                                                  .pColorAttachmentFormats = &format};
    const VkGraphicsPipelineCreateInfo info{.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                            .pNext = &rendering,
                                            .stageCount = 2,
                                            .pStages = stages,
                                            .pVertexInputState = &input,
                                            .pInputAssemblyState = &assembly,
                                            .pViewportState = &viewport,
                                            .pRasterizationState = &raster,
                                            .pMultisampleState = &multisample,
                                            .pColorBlendState = &blend,
                                            .pDynamicState = &dynamic,
                                            .layout = p.layout_};
    const VkResult result = vk.vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &p.pipeline_);
    vk.vkDestroyShaderModule(device, vs, nullptr);
    vk.vkDestroyShaderModule(device, fs, nullptr);
    check(result, "creating a graphics pipeline");
    return p;
}

Pipeline::Pipeline(Pipeline&& o) noexcept
    : device_(o.device_), point_(o.point_), layout_(std::exchange(o.layout_, VK_NULL_HANDLE)),
      pipeline_(std::exchange(o.pipeline_, VK_NULL_HANDLE)) {}

Pipeline::~Pipeline() {
    if (pipeline_) vk.vkDestroyPipeline(device_, pipeline_, nullptr);
    if (layout_) vk.vkDestroyPipelineLayout(device_, layout_, nullptr);
}

void Pipeline::bind(VkCommandBuffer cmd, VkDescriptorSet set, const Params& params, VkExtent2D extent) const {
    vk.vkCmdBindPipeline(cmd, point_, pipeline_);
    if (set) vk.vkCmdBindDescriptorSets(cmd, point_, layout_, 0, 1, &set, 0, nullptr);
    const bool graphics = point_ == VK_PIPELINE_BIND_POINT_GRAPHICS;
    vk.vkCmdPushConstants(cmd, layout_, graphics ? all_stages & ~VK_SHADER_STAGE_COMPUTE_BIT : VK_SHADER_STAGE_COMPUTE_BIT,
                          0, sizeof(Params), &params);
    if (!graphics) return;
    const VkViewport viewport{0, 0, static_cast<float>(extent.width), static_cast<float>(extent.height), 0, 1};
    const VkRect2D scissor{{0, 0}, extent};
    vk.vkCmdSetViewport(cmd, 0, 1, &viewport);
    vk.vkCmdSetScissor(cmd, 0, 1, &scissor);
}

Sampler::Sampler(VkDevice device) : device_(device) {
    const VkSamplerCreateInfo info{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                                   .magFilter = VK_FILTER_NEAREST,
                                   .minFilter = VK_FILTER_NEAREST,
                                   .addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                   .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                   .addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE};
    check(vk.vkCreateSampler(device, &info, nullptr, &sampler_), "creating a sampler");
}

Sampler::~Sampler() { vk.vkDestroySampler(device_, sampler_, nullptr); }

int run(const char* name, const std::function<bool(Device&)>& program) {
    try {
        bool ok = false;
        {
            Device device;  // destroyed before the count: its destruction is validated too
            std::printf("%s: device %s\n", name, device.name().c_str());
            ok = program(device);
        }
        std::printf("%s: %zu validation messages\n", name, validation_messages());
        return ok && validation_messages() == 0 ? 0 : 1;
    } catch (const NoDevice& e) {
        std::printf("%s: skipped: %s\n", name, e.what());
        return skip_code;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", name, e.what());
        return 1;
    }
}

}  // namespace consumer
