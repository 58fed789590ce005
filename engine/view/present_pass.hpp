// The frame's last step in the viewer: the renderer's linear radiance onto
// the window's swapchain image, which the graph imports (initial: UNDEFINED,
// waited for at colour output after the acquire; final: Usage::present).
// One compiled graph serves every swapchain image: target() rebinds the
// import to the image just acquired before the frame is recorded.
#pragma once

#include "gpu/context.hpp"
#include "xilight/graph/executable.hpp"

namespace xilight::view {

class PresentPass {
public:
    // encode: the swapchain is UNORM, so the shader applies the sRGB transfer function.
    PresentPass(const gpu::Context& context, VkFormat swapchain_format, bool encode);
    ~PresentPass();
    PresentPass(const PresentPass&) = delete;
    PresentPass& operator=(const PresentPass&) = delete;

    // Imports the swapchain image ("swapchain", `extent`) and adds the
    // "present" pass reading `radiance`; returns the image's handle after it.
    graph::ImageHandle add(graph::Graph& graph, graph::ImageHandle radiance, VkExtent2D extent);
    // Once `frame` is compiled: points the pass's descriptor at its radiance image.
    void bind(graph::ExecutableGraph& frame);
    // The swapchain image the next execution of `frame` writes.
    void target(graph::ExecutableGraph& frame, VkImage image, VkImageView view) const;

    VkFormat format() const { return format_; }

private:
    void draw(const graph::PassContext& pass) const;
    void release();

    VkDevice device_;
    VkFormat format_;
    VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    VkSampler sampler_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

// The handle of the image named `name` in `graph` (the renderer's "radiance",
// the viewer's "swapchain"); throws std::logic_error when there is none.
graph::ImageHandle find_image(const graph::Graph& graph, const std::string& name);

}  // namespace xilight::view
