#include "view/present_pass.hpp"

#include "gpu/layouts.hpp"
#include "spirv/fullscreen_vert.h"
#include "spirv/present_frag.h"
#include "view/screen_pipeline.hpp"

#include <stdexcept>

namespace xilight::view {

using gpu::check;
using graph::Usage;

graph::ImageHandle find_image(const graph::Graph& graph, const std::string& name) {
    const auto& resources = graph.resources();
    for (std::uint32_t i = 0; i < resources.size(); ++i)
        if (resources[i].is_image && resources[i].name() == name) return {i, 0, graph.id()};
    throw std::logic_error("the frame graph has no image '" + name + "'");
}

PresentPass::PresentPass(const gpu::Context& context, VkFormat swapchain_format, bool encode)
    : device_(context.device()), format_(swapchain_format) {
    try {
        set_layout_ = gpu::create_set_layout(device_, {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, VK_SHADER_STAGE_FRAGMENT_BIT, "present");
        layout_ = gpu::create_pipeline_layout(device_, set_layout_, 0, 0, "present");
        pipeline_ = make_screen_pipeline(device_, {.layout = layout_,
                                                   .vertex = fullscreen_vert,
                                                   .fragment = present_frag,
                                                   .color_format = format_,
                                                   .fragment_constant = encode ? VK_TRUE : VK_FALSE});
        const VkSamplerCreateInfo sampler{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                                          .magFilter = VK_FILTER_NEAREST, .minFilter = VK_FILTER_NEAREST};
        check(vkCreateSampler(device_, &sampler, nullptr, &sampler_), "creating the present sampler");
        const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
        const VkDescriptorPoolCreateInfo pool{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                              .maxSets = 1, .poolSizeCount = 1, .pPoolSizes = &size};
        check(vkCreateDescriptorPool(device_, &pool, nullptr, &pool_), "creating the present descriptor pool");
        const VkDescriptorSetAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                                .descriptorPool = pool_, .descriptorSetCount = 1,
                                                .pSetLayouts = &set_layout_};
        check(vkAllocateDescriptorSets(device_, &alloc, &set_), "allocating the present descriptor set");
    } catch (...) {
        release();
        throw;
    }
}

PresentPass::~PresentPass() { release(); }

void PresentPass::release() {
    if (pool_) vkDestroyDescriptorPool(device_, pool_, nullptr);
    if (sampler_) vkDestroySampler(device_, sampler_, nullptr);
    if (pipeline_) vkDestroyPipeline(device_, pipeline_, nullptr);
    if (layout_) vkDestroyPipelineLayout(device_, layout_, nullptr);
    if (set_layout_) vkDestroyDescriptorSetLayout(device_, set_layout_, nullptr);
    pool_ = VK_NULL_HANDLE;
    sampler_ = VK_NULL_HANDLE;
    pipeline_ = VK_NULL_HANDLE;
    layout_ = VK_NULL_HANDLE;
    set_layout_ = VK_NULL_HANDLE;
}

graph::ImageHandle PresentPass::add(graph::Graph& g, graph::ImageHandle radiance, VkExtent2D extent) {
    graph::ImageHandle target = g.import_image({
        .desc = {"swapchain", format_, extent},
        // The submission waits for the acquire semaphore at colour output.
        .initial = {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED},
        .final = graph::state_after(Usage::present)});
    g.add_pass("present", graph::PassKind::graphics,
               [&](graph::PassBuilder& b) {
                   b.read(radiance, Usage::sampled_fragment);
                   target = b.color_attachment(target, {.load = VK_ATTACHMENT_LOAD_OP_DONT_CARE});
               },
               [this](const graph::PassContext& pass) { draw(pass); });
    return target;
}

void PresentPass::bind(graph::ExecutableGraph& frame) {
    const VkDescriptorImageInfo image{sampler_, frame.view(find_image(frame.graph(), "radiance")),
                                      VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL};  // the graph's layout for sampling
    const VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, .dstSet = set_,
                                     .dstBinding = 0, .descriptorCount = 1,
                                     .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, .pImageInfo = &image};
    vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

void PresentPass::target(graph::ExecutableGraph& frame, VkImage image, VkImageView view) const {
    frame.rebind(find_image(frame.graph(), "swapchain"), image, view);
}

void PresentPass::draw(const graph::PassContext& pass) const {
    const VkViewport viewport{0, 0, float(pass.render_extent.width), float(pass.render_extent.height), 0, 1};
    const VkRect2D scissor{{0, 0}, pass.render_extent};
    vkCmdSetViewport(pass.cmd, 0, 1, &viewport);
    vkCmdSetScissor(pass.cmd, 0, 1, &scissor);
    vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set_, 0, nullptr);
    vkCmdDraw(pass.cmd, 3, 1, 0, 0);
}

}  // namespace xilight::view
