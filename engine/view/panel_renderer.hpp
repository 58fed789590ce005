// Draws Dear ImGui's draw data with Vulkan dynamic rendering, as a pass of
// the frame graph. Debian's ImGui 1.86 Vulkan back end needs a VkRenderPass
// (its init asserts one), which the render graph does not use, so this small
// renderer takes its place; ImGui's core and GLFW back end are used as shipped.
#pragma once

#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "xilight/graph/executable.hpp"

#include <optional>

namespace xilight::view {

class PanelRenderer {
public:
    // Needs the current ImGui context (it takes the font atlas from it).
    PanelRenderer(const gpu::Context& context, VkFormat target_format, bool target_is_srgb);
    ~PanelRenderer();
    PanelRenderer(const PanelRenderer&) = delete;
    PanelRenderer& operator=(const PanelRenderer&) = delete;

    // Adds the "panel" pass, which draws ImGui's draw data of the frame being
    // recorded over `target`; returns the target's handle after it.
    graph::ImageHandle add(graph::Graph& graph, graph::ImageHandle target);

private:
    void draw(const graph::PassContext& pass);
    void release();

    const gpu::Context& context_;
    VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    std::optional<gpu::Buffer> atlas_;     // width, height, then 8-bit coverage four to a word
    std::optional<gpu::Buffer> vertices_;  // grown as the panel needs
    std::optional<gpu::Buffer> indices_;
};

}  // namespace xilight::view
