// The frame's last step in the viewer: the renderer's linear radiance onto
// the window's swapchain image, which the graph imports (initial: UNDEFINED,
// waited for at colour output after the acquire; final: Usage::present).
// One compiled graph serves every swapchain image: target() rebinds the
// import to the image just acquired before the frame is recorded.
#pragma once

#include "gpu/context.hpp"
#include "image/display.hpp"
#include "xilight/graph/executable.hpp"

namespace xilight::view {

class PresentPass {
public:
    // encode: the swapchain is UNORM, so the shader applies the sRGB transfer
    // function. `display`: what PNG output shows, the window shows too.
    PresentPass(const gpu::Context& context, VkFormat swapchain_format, bool encode, const image::Display& display);
    ~PresentPass();
    PresentPass(const PresentPass&) = delete;
    PresentPass& operator=(const PresentPass&) = delete;

    // Imports the swapchain image ("swapchain", `extent`) and adds the
    // "present" pass reading `radiance` (through the descriptor set the graph
    // writes from that use); returns the image's handle after it.
    graph::ImageHandle add(graph::Graph& graph, graph::ImageHandle radiance, VkExtent2D extent);
    // The swapchain image the next execution of `frame` (the graph add() was last given) writes.
    void target(graph::ExecutableGraph& frame, VkImage image, VkImageView view) const;

    VkFormat format() const { return format_; }

private:
    void draw(const graph::PassContext& pass) const;
    void release();

    VkDevice device_;
    VkFormat format_;
    image::Display display_;
    VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    VkSampler sampler_ = VK_NULL_HANDLE;
    graph::ImageHandle swapchain_;  // in the graph add() was last given
};

}  // namespace xilight::view
