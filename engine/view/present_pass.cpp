#include "view/present_pass.hpp"

#include "gpu/layouts.hpp"
#include "spirv/fullscreen_vert.h"
#include "spirv/present_frag.h"
#include "view/screen_pipeline.hpp"

#include <cmath>
#include <stdexcept>

namespace xilight::view {

using gpu::check;
using graph::Usage;

namespace {

struct DisplayConstants {  // present.frag's push constants
    float scale;
    std::int32_t curve;
};
static_assert(static_cast<int>(image::ToneCurve::khr_neutral) == 1 && static_cast<int>(image::ToneCurve::aces) == 2,
              "present.frag numbers the curves so");

}  // namespace

PresentPass::PresentPass(const gpu::Context& context, VkFormat swapchain_format, bool encode,
                         const image::Display& display)
    : device_(context.device()), format_(swapchain_format), display_(display) {
    try {
        // The layout of the set the graph makes from add()'s sampled_fragment use with a sampler.
        set_layout_ = gpu::create_set_layout(device_, {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, VK_SHADER_STAGE_FRAGMENT_BIT, "present");
        layout_ = gpu::create_pipeline_layout(device_, set_layout_, VK_SHADER_STAGE_FRAGMENT_BIT,
                                              sizeof(DisplayConstants), "present");
        pipeline_ = make_screen_pipeline(device_, {.layout = layout_,
                                                   .vertex = fullscreen_vert,
                                                   .fragment = present_frag,
                                                   .color_format = format_,
                                                   .fragment_constant = encode ? VK_TRUE : VK_FALSE});
        const VkSamplerCreateInfo sampler{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                                          .magFilter = VK_FILTER_NEAREST, .minFilter = VK_FILTER_NEAREST};
        check(vkCreateSampler(device_, &sampler, nullptr, &sampler_), "creating the present sampler");
    } catch (...) {
        release();
        throw;
    }
}

PresentPass::~PresentPass() { release(); }

void PresentPass::release() {
    if (sampler_) vkDestroySampler(device_, sampler_, nullptr);
    if (pipeline_) vkDestroyPipeline(device_, pipeline_, nullptr);
    if (layout_) vkDestroyPipelineLayout(device_, layout_, nullptr);
    if (set_layout_) vkDestroyDescriptorSetLayout(device_, set_layout_, nullptr);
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
                   b.read(radiance, Usage::sampled_fragment, {.binding = 0, .sampler = sampler_});
                   target = b.color_attachment(target, {.load = VK_ATTACHMENT_LOAD_OP_DONT_CARE});
               },
               [this](const graph::PassContext& pass) { draw(pass); });
    swapchain_ = target;
    return target;
}

void PresentPass::target(graph::ExecutableGraph& frame, VkImage image, VkImageView view) const {
    frame.rebind(swapchain_, image, view);
}

void PresentPass::draw(const graph::PassContext& pass) const {
    const VkViewport viewport{0, 0, float(pass.render_extent.width), float(pass.render_extent.height), 0, 1};
    const VkRect2D scissor{{0, 0}, pass.render_extent};
    vkCmdSetViewport(pass.cmd, 0, 1, &viewport);
    vkCmdSetScissor(pass.cmd, 0, 1, &scissor);
    vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    const VkDescriptorSet set = pass.descriptor_set();
    vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
    const DisplayConstants constants{std::exp2(display_.exposure), static_cast<std::int32_t>(display_.curve)};
    vkCmdPushConstants(pass.cmd, layout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof constants, &constants);
    vkCmdDraw(pass.cmd, 3, 1, 0, 0);
}

}  // namespace xilight::view
