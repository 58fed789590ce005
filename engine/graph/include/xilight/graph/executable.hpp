// A compiled graph bound to a Vulkan device: what the graph makes is created
// and allocated, ready to be recorded into command buffers frame after frame.
#pragma once

#include "xilight/graph/allocator.hpp"
#include "xilight/graph/pass_context.hpp"
#include "xilight/graph/plan.hpp"
#include "xilight/graph/vulkan_functions.hpp"

#include <vulkan/vulkan.h>

#include <memory>
#include <optional>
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
    bool debug_utils = false;        // VK_EXT_debug_utils is enabled on the instance: labels and names
    // Required: every Vulkan function the graph calls is loaded through it.
    PFN_vkGetInstanceProcAddr get_instance_proc_addr = nullptr;
    // Optional: used for every object the graph creates and destroys.
    const VkAllocationCallbacks* allocation_callbacks = nullptr;
    // Optional: where device memory comes from (default: vkAllocateMemory per
    // block). Must outlive the ExecutableGraph.
    MemoryAllocator* allocator = nullptr;
};

// Whether PassContext checks the handles a pass asks for, unless the options
// say: chosen when the library is built (the CMake option
// XILIGHT_GRAPH_CHECKED_ACCESS, on by default), never by the engine's NDEBUG.
bool checked_access_by_default() noexcept;

struct ExecutableOptions {
    bool alias_memory = true;  // transients with disjoint lifetimes share memory
    // Frames the engine may have on the GPU at once: transients, host_write
    // buffers, query pools and descriptor sets exist this many times.
    std::uint32_t frames_in_flight = 1;
    bool timestamps = true;  // per-pass GPU timestamps (when the queue has them)
    bool checked_access = checked_access_by_default();  // PassContext refuses undeclared handles
};

struct PassTiming {
    std::string pass;
    double milliseconds = 0.0;
    PassHandle handle;  // the pass as add_pass returned it
};

struct FrameTimings {
    std::uint64_t frame = 0;  // which recorded frame they belong to
    std::vector<PassTiming> passes;
};

// Thrown when a Vulkan call fails; what() names the call and the result.
class VulkanError : public std::runtime_error {
public:
    VulkanError(const std::string& what_was_done, VkResult result);
    VkResult result() const { return result_; }

private:
    VkResult result_;
};

std::string result_name(VkResult result);

namespace detail {
class Physical;
class Descriptors;
class Timestamps;
struct Copy;
}  // namespace detail

class ExecutableGraph {
public:
    // Compiles `graph` against the device (memory requirements and format
    // features from it) and creates what it makes. Throws GraphError or VulkanError.
    ExecutableGraph(const DeviceContext& device, Graph graph, ExecutableOptions options = {});
    // The device must be idle with respect to this graph's frames.
    ~ExecutableGraph();
    ExecutableGraph(const ExecutableGraph&) = delete;
    ExecutableGraph& operator=(const ExecutableGraph&) = delete;

    // Records the next frame (barriers, dynamic rendering, debug labels,
    // timestamps, then each pass's callback) into `cmd`. Frame n uses
    // per-frame set n % frames_in_flight: the GPU must have finished frame
    // n - frames_in_flight before it is recorded. Frames must be submitted in
    // the order they were recorded. A recording may be submitted more than
    // once only when the graph has no persistent or tracked resources (their
    // barriers depend on what the previous frame left). When it throws (a
    // pass callback, or the access check refusing a handle), the graph is as
    // it was before the call: throw the command buffer away and record the
    // frame again.
    void record(VkCommandBuffer cmd);

    std::uint64_t frames_recorded() const { return frames_; }
    std::uint32_t frames_in_flight() const { return options_.frames_in_flight; }
    // The per-frame set the next record() will use.
    std::uint32_t next_slot() const { return static_cast<std::uint32_t>(frames_ % options_.frames_in_flight); }

    // Swap the engine-owned handle behind an import (a new swapchain image);
    // takes effect at the next record(), descriptor sets included.
    void rebind(ImageHandle image, VkImage vk_image, VkImageView view);
    void rebind(BufferHandle buffer, VkBuffer vk_buffer);

    // host_write buffers: the mapped memory of the copy the last recorded
    // frame reads (before any record: of the next frame). Fill it between
    // record() and the submission.
    void* host_memory(BufferHandle buffer) const;

    // GPU time of each scheduled pass in the last recorded frame; waits for
    // it to finish. Empty without timestamps.
    std::vector<PassTiming> timings() const;
    // Without waiting: the latest frame whose timings were collected (when a
    // later frame reused its set, so it had finished), if any.
    std::optional<FrameTimings> latest_timings() const { return latest_timings_; }

    // Physical handles of per-frame set `slot` (persistent resources with a
    // history: the copies the next frame writes and reads). Views are made
    // on first request for a part not declared by any pass.
    VkImage image(ImageHandle handle, std::uint32_t slot = 0) const;
    VkImageView view(ImageHandle handle, const Subresources& range = {}, std::uint32_t slot = 0) const;
    VkBuffer buffer(BufferHandle handle, std::uint32_t slot = 0) const;
    // The layout the graph made for a pass's bindings (null without bindings);
    // passes that declare the same bindings share one.
    VkDescriptorSetLayout set_layout(PassHandle pass) const;
    VkDescriptorSetLayout set_layout(const std::string& pass) const;

    const Graph& graph() const { return graph_; }
    const CompiledPlan& plan() const { return plan_; }
    const VulkanFunctions& vk() const { return vk_; }
    VkDeviceSize device_memory_bytes() const { return allocated_bytes_; }
    // False when `graph` would compile differently (extent, passes, uses).
    bool matches(const Graph& graph) const { return graph.signature() == signature_; }

    // Switch a conditional pass (PassBuilder::set_conditional) on or off for
    // the executions recorded from now on; no recompilation, no new layouts.
    // Off, it issues its barriers but records nothing (no callback, no
    // rendering), so the persistent resources it writes keep their contents.
    void set_enabled(PassHandle pass, bool enabled);
    bool enabled(PassHandle pass) const;

private:
    friend class PassContext;
    std::vector<detail::Copy*> clear_new_persistent(VkCommandBuffer cmd);
    void issue(VkCommandBuffer cmd, const BarrierBatch& batch, std::uint32_t slot);
    void begin_rendering(VkCommandBuffer cmd, const PassDecl& pass, std::uint32_t slot, VkExtent2D& extent);

    DeviceContext device_;
    VulkanFunctions vk_;
    ExecutableOptions options_;
    Graph graph_;
    CompiledPlan plan_;
    std::string signature_;
    std::unique_ptr<MemoryAllocator> own_allocator_;  // when the engine gives none
    std::unique_ptr<detail::Physical> physical_;      // images, buffers, views, memory and tracked states
    std::unique_ptr<detail::Descriptors> descriptors_;
    std::unique_ptr<detail::Timestamps> timestamps_;
    VkDeviceSize allocated_bytes_ = 0;
    std::uint64_t frames_ = 0;
    std::optional<FrameTimings> latest_timings_;
    std::vector<bool> disabled_;  // per pass of the graph: a conditional pass switched off
};

}  // namespace xilight::graph
