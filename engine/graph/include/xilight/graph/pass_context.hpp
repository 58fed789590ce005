// What a pass's record callback can see: the command buffer, and the
// physical handles of the resources the pass declared, for the frame being
// recorded.
#pragma once

#include "xilight/graph/graph.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>

namespace xilight::graph {

class ExecutableGraph;

class PassContext {
public:
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkExtent2D render_extent{0, 0};  // graphics passes: the attachments' extent (of their mip level)
    std::uint64_t frame = 0;         // the number of the frame being recorded (0 for the first)
    std::uint32_t slot = 0;          // its per-frame set: frame % frames_in_flight

    const PassDecl& pass() const { return *pass_; }

    // With checked access (debug builds, or ExecutableOptions::checked_access)
    // these throw GraphError for a handle the pass did not declare, at a
    // version it did not use, or from another graph.
    VkImage image(ImageHandle handle) const;
    // The view of the part of the image the pass declared (the whole image
    // when it declared several parts); a view of any part with `range`.
    VkImageView view(ImageHandle handle) const;
    VkImageView view(ImageHandle handle, const Subresources& range) const;
    VkBuffer buffer(BufferHandle handle) const;
    void* host_memory(BufferHandle handle) const;  // host_write buffers: this frame's copy

    // The pass's descriptor set, written from the uses it declared with a
    // binding (Graph::set_layout_bindings); VK_NULL_HANDLE when it has none.
    VkDescriptorSet descriptor_set() const { return set_; }

private:
    friend class ExecutableGraph;
    void check(std::uint32_t graph_id, std::uint32_t resource, std::uint32_t version, bool is_image) const;
    const ExecutableGraph* executable_ = nullptr;
    const PassDecl* pass_ = nullptr;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    bool checked_ = false;
};

}  // namespace xilight::graph
