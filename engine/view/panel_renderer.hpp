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
    // recorded over `target`; returns the target's handle after it. Its
    // vertices and indices are buffers of the graph that the host fills while
    // the frame is recorded, one copy per frame in flight.
    graph::ImageHandle add(graph::Graph& graph, graph::ImageHandle target);

    // What one frame's panel may draw; more is left out, with a note.
    static constexpr std::size_t max_vertices = 1 << 16;
    static constexpr std::size_t max_indices = 3 << 16;

private:
    void draw(const graph::PassContext& pass, graph::BufferHandle vertices, graph::BufferHandle indices);
    void release();

    const gpu::Context& context_;
    VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    std::optional<gpu::Buffer> atlas_;  // width, height, then 8-bit coverage four to a word
    bool told_of_overflow_ = false;
};

}  // namespace xilight::view
