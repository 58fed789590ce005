// A compiled graph bound to a Vulkan device: transient resources created and
// allocated, ready to be recorded into command buffers again and again.
#pragma once

#include "xilight/graph/plan.hpp"

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

namespace xilight::graph {

// The device the graph runs on. The device must have Vulkan 1.3 with the
// synchronization2 and dynamicRendering features enabled.
struct DeviceContext {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physical_device = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    std::uint32_t queue_family = 0;  // the queue the recorded commands are submitted to
    bool debug_utils = false;        // VK_EXT_debug_utils is enabled on the instance
};

struct PassTiming {
    std::string pass;
    double milliseconds = 0.0;
};

// Thrown when a Vulkan call fails; what() names the call and the result.
class VulkanError : public std::runtime_error {
public:
    VulkanError(const std::string& what_was_done, VkResult result);
    VkResult result() const { return result_; }

private:
    VkResult result_;
};

class ExecutableGraph {
public:
    // Compiles `graph` (options.memory is replaced by the device's answer)
    // and creates its transients. Throws GraphError or VulkanError.
    ExecutableGraph(const DeviceContext& device, Graph graph, CompileOptions options = {});
    ~ExecutableGraph();
    ExecutableGraph(const ExecutableGraph&) = delete;
    ExecutableGraph& operator=(const ExecutableGraph&) = delete;

    // Records every pass (barriers, dynamic rendering, debug labels,
    // timestamps, then the pass's callback) into `cmd`.
    void record(VkCommandBuffer cmd);

    // Swap the engine-owned handle behind an import (a new swapchain image);
    // takes effect at the next record().
    void rebind(ImageHandle image, VkImage vk_image, VkImageView view);
    void rebind(BufferHandle buffer, VkBuffer vk_buffer);

    // GPU time of each scheduled pass in the last execution; empty when the
    // queue has no timestamps. Call after that execution has finished.
    std::vector<PassTiming> timings() const;

    VkImage image(ImageHandle handle) const { return images_.at(handle.index); }
    VkImageView view(ImageHandle handle) const { return views_.at(handle.index); }
    VkBuffer buffer(BufferHandle handle) const { return buffers_.at(handle.index); }

    const Graph& graph() const { return graph_; }
    const CompiledPlan& plan() const { return plan_; }
    VkDeviceSize device_memory_bytes() const { return allocated_bytes_; }
    // False when `graph` would compile differently (extent, passes, uses).
    bool matches(const Graph& graph) const { return graph.signature() == signature_; }

private:
    void create_transients();
    void destroy();
    void begin_rendering(VkCommandBuffer cmd, const PassDecl& pass, VkExtent2D& extent) const;
    void issue(VkCommandBuffer cmd, const BarrierBatch& batch) const;

    DeviceContext device_;
    Graph graph_;
    CompiledPlan plan_;
    std::string signature_;
    std::vector<VkImage> images_;
    std::vector<VkImageView> views_;
    std::vector<VkBuffer> buffers_;
    std::vector<bool> owned_;  // created by the graph (not imported)
    std::vector<VkDeviceMemory> memory_;
    VkDeviceSize allocated_bytes_ = 0;
    VkQueryPool timestamps_ = VK_NULL_HANDLE;
    double timestamp_period_ns_ = 1.0;
    PFN_vkCmdBeginDebugUtilsLabelEXT begin_label_ = nullptr;
    PFN_vkCmdEndDebugUtilsLabelEXT end_label_ = nullptr;
};

}  // namespace xilight::graph
