#include "support.hpp"

#include "gpu/shader.hpp"
#include "no_device.hpp"

#include <cstdint>
#include <cstring>
#include <iostream>
#include <exception>

// The generated headers use uint32_t without including anything.
#include "test_spirv/fullscreen.vert.h"

namespace xilight::gpu_tests {
namespace {

constexpr VkShaderStageFlags graphics_stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

// Set 0 is `graph_layout` when given (not owned), else made from `bindings`.
void layouts(VkDevice device, Pipeline& p, const std::vector<VkDescriptorType>& bindings, VkShaderStageFlags stages,
             VkShaderStageFlags push_stages, VkDescriptorSetLayout graph_layout = VK_NULL_HANDLE) {
    VkDescriptorSetLayout set_layout = graph_layout;
    if (!set_layout) {
        std::vector<VkDescriptorSetLayoutBinding> list;
        for (std::uint32_t i = 0; i < bindings.size(); ++i) list.push_back({i, bindings[i], 1, stages, nullptr});
        const VkDescriptorSetLayoutCreateInfo set_info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                                       .bindingCount = static_cast<std::uint32_t>(list.size()),
                                                       .pBindings = list.data()};
        gpu::check(vkCreateDescriptorSetLayout(device, &set_info, nullptr, &set_layout), "creating a set layout");
        p.set_layout = {device, set_layout};
    }
    const VkPushConstantRange push{push_stages, 0, sizeof(Params)};
    const VkPipelineLayoutCreateInfo info{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                          .setLayoutCount = 1,
                                          .pSetLayouts = &set_layout,
                                          .pushConstantRangeCount = 1,
                                          .pPushConstantRanges = &push};
    VkPipelineLayout layout = VK_NULL_HANDLE;
    gpu::check(vkCreatePipelineLayout(device, &info, nullptr, &layout), "creating a pipeline layout");
    p.layout = {device, layout};
}

}  // namespace

void GraphGpuTest::SetUp() {
    try {
        context_ = std::make_unique<gpu::Context>(gpu::ContextOptions{.validation = true});
    } catch (const std::exception& e) {
        XILIGHT_NO_DEVICE("no Vulkan 1.3 device with validation could be created: " << e.what());
    }
    std::cout << "device: " << context_->device_name() << " (" << context_->driver_info() << ")\n";
}

void GraphGpuTest::TearDown() {
    if (!context_) return;
    vkDeviceWaitIdle(context_->device());
    std::cout << "validation messages: " << context_->validation_messages() << "\n";
    EXPECT_EQ(context_->validation_messages(), 0u) << "the validation layers reported problems (printed above)";
}

namespace {

Pipeline make_compute_pipeline(VkDevice device, std::span<const std::uint32_t> spirv,
                               const std::vector<VkDescriptorType>& bindings, VkDescriptorSetLayout graph_layout) {
    Pipeline p;
    p.bind_point = VK_PIPELINE_BIND_POINT_COMPUTE;
    layouts(device, p, bindings, VK_SHADER_STAGE_COMPUTE_BIT, VK_SHADER_STAGE_COMPUTE_BIT, graph_layout);
    const gpu::ShaderModule shader(device, spirv, "test compute shader");
    const VkComputePipelineCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
        .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                  .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                  .module = shader.handle(),
                  .pName = "main"},
        .layout = p.layout.get()};
    VkPipeline pipeline = VK_NULL_HANDLE;
    gpu::check(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
               "creating a compute pipeline");
    p.pipeline = {device, pipeline};
    return p;
}

}  // namespace

Pipeline compute_pipeline(VkDevice device, std::span<const std::uint32_t> spirv,
                          const std::vector<VkDescriptorType>& bindings) {
    return make_compute_pipeline(device, spirv, bindings, VK_NULL_HANDLE);
}

Pipeline compute_pipeline(VkDevice device, std::span<const std::uint32_t> spirv, VkDescriptorSetLayout graph_layout) {
    return make_compute_pipeline(device, spirv, {}, graph_layout);
}

Pipeline graphics_pipeline(VkDevice device, const GraphicsPipelineDesc& desc) {
    Pipeline p;
    p.bind_point = VK_PIPELINE_BIND_POINT_GRAPHICS;
    layouts(device, p, desc.bindings, VK_SHADER_STAGE_FRAGMENT_BIT, graphics_stages, desc.graph_layout);
    const gpu::ShaderModule vertex(device, fullscreen_vert, "fullscreen.vert");
    std::vector<VkPipelineShaderStageCreateInfo> stages = {
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
         .stage = VK_SHADER_STAGE_VERTEX_BIT,
         .module = vertex.handle(),
         .pName = "main"}};
    std::unique_ptr<gpu::ShaderModule> fragment;
    if (!desc.fragment.empty()) {
        fragment = std::make_unique<gpu::ShaderModule>(device, desc.fragment, "test fragment shader");
        stages.push_back({.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                          .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
                          .module = fragment->handle(),
                          .pName = "main"});
    }
    const VkPipelineVertexInputStateCreateInfo vertex_input{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    const VkPipelineInputAssemblyStateCreateInfo assembly{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
        .topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST};
    const VkPipelineViewportStateCreateInfo viewport{.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
                                                     .viewportCount = 1,
                                                     .scissorCount = 1};
    const VkPipelineRasterizationStateCreateInfo raster{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
        .polygonMode = VK_POLYGON_MODE_FILL,
        .cullMode = VK_CULL_MODE_NONE,
        .lineWidth = 1.0f};
    const VkPipelineMultisampleStateCreateInfo multisample{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
        .rasterizationSamples = desc.samples};
    const bool has_depth = desc.depth_format != VK_FORMAT_UNDEFINED;
    const VkPipelineDepthStencilStateCreateInfo depth{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
        .depthTestEnable = has_depth,
        .depthWriteEnable = has_depth,
        .depthCompareOp = VK_COMPARE_OP_LESS};
    const std::vector<VkPipelineColorBlendAttachmentState> blend_attachments(
        desc.color_formats.size(), {.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                                      VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT});
    const VkPipelineColorBlendStateCreateInfo blend{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
        .attachmentCount = static_cast<std::uint32_t>(blend_attachments.size()),
        .pAttachments = blend_attachments.data()};
    const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    const VkPipelineDynamicStateCreateInfo dynamic{.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
                                                   .dynamicStateCount = 2,
                                                   .pDynamicStates = dynamic_states};
    // Dynamic rendering: the attachment formats replace a render pass.
    const VkPipelineRenderingCreateInfo rendering{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
        .colorAttachmentCount = static_cast<std::uint32_t>(desc.color_formats.size()),
        .pColorAttachmentFormats = desc.color_formats.data(),
        .depthAttachmentFormat = desc.depth_format};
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
                                            .pColorBlendState = &blend,
                                            .pDynamicState = &dynamic,
                                            .layout = p.layout.get()};
    VkPipeline pipeline = VK_NULL_HANDLE;
    gpu::check(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
               "creating a graphics pipeline");
    p.pipeline = {device, pipeline};
    return p;
}

void bind(VkCommandBuffer cmd, const Pipeline& pipeline, VkDescriptorSet set, const Params& params,
          VkExtent2D extent) {
    vkCmdBindPipeline(cmd, pipeline.bind_point, pipeline.pipeline.get());
    if (set) vkCmdBindDescriptorSets(cmd, pipeline.bind_point, pipeline.layout.get(), 0, 1, &set, 0, nullptr);
    const bool graphics = pipeline.bind_point == VK_PIPELINE_BIND_POINT_GRAPHICS;
    const VkShaderStageFlags push_stages = graphics ? graphics_stages : VkShaderStageFlags{VK_SHADER_STAGE_COMPUTE_BIT};
    vkCmdPushConstants(cmd, pipeline.layout.get(), push_stages, 0, sizeof(Params), &params);
    if (!graphics) return;
    const VkViewport viewport{0.0f, 0.0f, static_cast<float>(extent.width), static_cast<float>(extent.height),
                              0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

Descriptors::Descriptors(VkDevice device) : device_(device) {
    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 32},
                                          {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 32},
                                          {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 32}};
    const VkDescriptorPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                          .maxSets = 32,
                                          .poolSizeCount = 3,
                                          .pPoolSizes = sizes};
    VkDescriptorPool pool = VK_NULL_HANDLE;
    gpu::check(vkCreateDescriptorPool(device, &info, nullptr, &pool), "creating a descriptor pool");
    pool_ = {device, pool};
    nearest_ = nearest_sampler(device);
}

VkDescriptorSet Descriptors::allocate(const Pipeline& pipeline) {
    const VkDescriptorSetLayout layout = pipeline.set_layout.get();
    const VkDescriptorSetAllocateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                           .descriptorPool = pool_.get(),
                                           .descriptorSetCount = 1,
                                           .pSetLayouts = &layout};
    VkDescriptorSet set = VK_NULL_HANDLE;
    gpu::check(vkAllocateDescriptorSets(device_, &info, &set), "allocating a descriptor set");
    return set;
}

void Descriptors::sampled(VkDescriptorSet set, std::uint32_t binding, VkImageView view) const {
    const VkDescriptorImageInfo image{nearest_.get(), view, VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL};
    const VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                     .dstSet = set,
                                     .dstBinding = binding,
                                     .descriptorCount = 1,
                                     .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                     .pImageInfo = &image};
    vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

void Descriptors::storage_image(VkDescriptorSet set, std::uint32_t binding, VkImageView view) const {
    const VkDescriptorImageInfo image{VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL};
    const VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                     .dstSet = set,
                                     .dstBinding = binding,
                                     .descriptorCount = 1,
                                     .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                     .pImageInfo = &image};
    vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

void Descriptors::storage_buffer(VkDescriptorSet set, std::uint32_t binding, VkBuffer buffer) const {
    const VkDescriptorBufferInfo info{buffer, 0, VK_WHOLE_SIZE};
    const VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                     .dstSet = set,
                                     .dstBinding = binding,
                                     .descriptorCount = 1,
                                     .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                     .pBufferInfo = &info};
    vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

Image::Image(const gpu::Context& context, VkFormat format, VkExtent2D extent, VkImageUsageFlags usage,
             std::uint32_t layers) {
    const VkDevice device = context.device();
    const VkImageCreateInfo info{.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
                                 .imageType = VK_IMAGE_TYPE_2D,
                                 .format = format,
                                 .extent = {extent.width, extent.height, 1},
                                 .mipLevels = 1,
                                 .arrayLayers = layers,
                                 .samples = VK_SAMPLE_COUNT_1_BIT,
                                 .tiling = VK_IMAGE_TILING_OPTIMAL,
                                 .usage = usage,
                                 .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
                                 .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED};
    VkImage image = VK_NULL_HANDLE;
    gpu::check(vkCreateImage(device, &info, nullptr, &image), "creating an engine image");
    image_ = {device, image};
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device, image, &req);
    const VkMemoryAllocateInfo alloc{
        .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
        .allocationSize = req.size,
        .memoryTypeIndex = context.memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)};
    VkDeviceMemory memory = VK_NULL_HANDLE;
    gpu::check(vkAllocateMemory(device, &alloc, nullptr, &memory), "allocating an engine image");
    memory_ = {device, memory};
    gpu::check(vkBindImageMemory(device, image, memory, 0), "binding an engine image");
    const VkImageViewCreateInfo view_info{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                                          .image = image,
                                          .viewType = layers == 1 ? VK_IMAGE_VIEW_TYPE_2D : VK_IMAGE_VIEW_TYPE_2D_ARRAY,
                                          .format = format,
                                          .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, layers}};
    VkImageView view = VK_NULL_HANDLE;
    gpu::check(vkCreateImageView(device, &view_info, nullptr, &view), "creating an engine image view");
    view_ = {device, view};
}

ReusableCommands::ReusableCommands(const gpu::Context& context) : context_(context) {
    const VkDevice device = context.device();
    const VkCommandPoolCreateInfo pool_info{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                            .queueFamilyIndex = context.queue_family()};
    VkCommandPool pool = VK_NULL_HANDLE;
    gpu::check(vkCreateCommandPool(device, &pool_info, nullptr, &pool), "creating a command pool");
    pool_ = {device, pool};
    const VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                            .commandPool = pool,
                                            .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                            .commandBufferCount = 1};
    gpu::check(vkAllocateCommandBuffers(device, &alloc, &cmd_), "allocating a command buffer");
    const VkFenceCreateInfo fence_info{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence = VK_NULL_HANDLE;
    gpu::check(vkCreateFence(device, &fence_info, nullptr, &fence), "creating a fence");
    fence_ = {device, fence};
}

void ReusableCommands::record(const std::function<void(VkCommandBuffer)>& commands) {
    const VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    gpu::check(vkBeginCommandBuffer(cmd_, &begin), "beginning a reusable command buffer");
    commands(cmd_);
    gpu::check(vkEndCommandBuffer(cmd_), "ending a reusable command buffer");
}

void ReusableCommands::submit_and_wait() {
    const VkFence fence = fence_.get();
    gpu::check(vkResetFences(context_.device(), 1, &fence), "resetting a fence");
    const VkCommandBufferSubmitInfo cmd_info{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO,
                                             .commandBuffer = cmd_};
    const VkSubmitInfo2 submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
                               .commandBufferInfoCount = 1,
                               .pCommandBufferInfos = &cmd_info};
    gpu::check(vkQueueSubmit2(context_.queue(), 1, &submit, fence), "submitting a reusable command buffer");
    gpu::check(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, UINT64_MAX), "waiting for a fence");
}

Owned<VkSampler, vkDestroySampler> nearest_sampler(VkDevice device) {
    const VkSamplerCreateInfo info{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                                   .magFilter = VK_FILTER_NEAREST,
                                   .minFilter = VK_FILTER_NEAREST,
                                   .addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                   .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                   .addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE};
    VkSampler sampler = VK_NULL_HANDLE;
    gpu::check(vkCreateSampler(device, &info, nullptr, &sampler), "creating a sampler");
    return {device, sampler};
}

void clear_outside_the_graph(const gpu::Context& context, const Image& image, float value) {
    context.submit_and_wait([&](VkCommandBuffer cmd) {
        const VkImageMemoryBarrier2 barrier{.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
                                            .srcStageMask = VK_PIPELINE_STAGE_2_NONE,
                                            .dstStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                                            .dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                            .oldLayout = VK_IMAGE_LAYOUT_UNDEFINED,
                                            .newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                            .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                            .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                            .image = image.image(),
                                            .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}};
        const VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                                          .imageMemoryBarrierCount = 1,
                                          .pImageMemoryBarriers = &barrier};
        vkCmdPipelineBarrier2(cmd, &dependency);
        const VkClearColorValue colour{{value, value, value, value}};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(cmd, image.image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &colour, 1, &range);
    });
}

void expect_coordinates_added(const std::vector<float>& texels, VkExtent2D extent, float initial, float times) {
    std::uint32_t wrong = 0;
    for (std::uint32_t y = 0; y < extent.height; ++y) {
        for (std::uint32_t x = 0; x < extent.width; ++x) {
            const float* t = &texels[4 * (x + y * extent.width)];
            wrong += t[0] == initial + times * static_cast<float>(x) && t[1] == initial + times * static_cast<float>(y) &&
                             t[2] == initial && t[3] == initial + times
                         ? 0
                         : 1;
        }
    }
    EXPECT_EQ(wrong, 0u) << "texels differ from " << initial << " + " << times << " * (x, y, 0, 1); texel 1 is ("
                         << texels[4] << ", " << texels[5] << ", " << texels[6] << ", " << texels[7] << ")";
}

void dispatch_over(VkCommandBuffer cmd, VkExtent2D extent) {
    vkCmdDispatch(cmd, (extent.width + 7) / 8, (extent.height + 7) / 8, 1);
}

void draw_fullscreen(VkCommandBuffer cmd) { vkCmdDraw(cmd, 3, 1, 0, 0); }

void copy_image_to_buffer(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, VkBuffer buffer,
                          std::uint32_t layers, std::uint32_t depth) {
    const VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, layers},
                                   .imageExtent = {extent.width, extent.height, depth}};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
}

void transfer_to_host_barrier(VkCommandBuffer cmd, VkBuffer buffer) {
    const VkBufferMemoryBarrier2 barrier{.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2,
                                         .srcStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                                         .srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                         .dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT,
                                         .dstAccessMask = VK_ACCESS_2_HOST_READ_BIT,
                                         .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                         .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                         .buffer = buffer,
                                         .size = VK_WHOLE_SIZE};
    const VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                                      .bufferMemoryBarrierCount = 1,
                                      .pBufferMemoryBarriers = &barrier};
    vkCmdPipelineBarrier2(cmd, &dependency);
}

gpu::Buffer readback_buffer(const gpu::Context& context, VkDeviceSize size, const char* name) {
    gpu::Buffer buffer(context, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, name);
    std::memset(buffer.mapped(), 0xff, size);  // NaNs: a value never written cannot pass by luck
    return buffer;
}

void add_copy_out(graph::Graph& graph, graph::ImageHandle image, graph::BufferHandle& readback, VkExtent2D extent,
                  std::uint32_t layers, std::uint32_t depth) {
    const graph::BufferHandle overwritten = readback;  // a version the pass declares, for pass.buffer()
    graph.add_pass("copy_out", graph::PassKind::transfer, [&](graph::PassBuilder& b) {
        b.read(image, graph::Usage::transfer_src);
        readback = b.write(readback, graph::Usage::transfer_dst);
    }, [=](const graph::PassContext& pass) {
        copy_image_to_buffer(pass.cmd, pass.image(image), extent, pass.buffer(overwritten), layers, depth);
    });
}

void add_copy_out(graph::Graph& graph, graph::BufferHandle buffer, graph::BufferHandle& readback, VkDeviceSize bytes) {
    const graph::BufferHandle overwritten = readback;
    graph.add_pass("copy_out", graph::PassKind::transfer, [&](graph::PassBuilder& b) {
        b.read(buffer, graph::Usage::transfer_src);
        readback = b.write(readback, graph::Usage::transfer_dst);
    }, [=](const graph::PassContext& pass) {
        const VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(pass.cmd, pass.buffer(buffer), pass.buffer(overwritten), 1, &region);
    });
}

graph::BufferHandle import_readback(graph::Graph& graph, const gpu::Buffer& buffer, const std::string& name,
                                    const graph::ResourceState& initial) {
    // Filled member by member: GCC 12 warns falsely about the std::string of
    // a designated-initializer temporary.
    graph::ImportedBuffer readback;
    readback.desc = {name, buffer.size()};
    readback.buffer = buffer.handle();
    readback.initial = initial;
    readback.final = graph::state_after(graph::Usage::host_read);
    return graph.import_buffer(readback);
}

std::vector<float> floats(const gpu::Buffer& buffer) {
    std::vector<float> values(buffer.size() / sizeof(float));
    std::memcpy(values.data(), buffer.mapped(), values.size() * sizeof(float));
    return values;
}

}  // namespace xilight::gpu_tests
