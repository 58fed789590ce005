// Internal: the descriptor set of each pass that declared uses with binding
// numbers, one per frame in flight, written from the physical resources and
// rewritten where a handle changed (a rebind, a history swap).
#pragma once

#include "physical.hpp"

#include <vector>

namespace xilight::graph::detail {

class Descriptors {
public:
    Descriptors(const VulkanFunctions& vk, const DeviceContext& device, const Graph& graph, const CompiledPlan& plan,
                std::uint32_t slots);
    ~Descriptors();
    Descriptors(const Descriptors&) = delete;
    Descriptors& operator=(const Descriptors&) = delete;

    // Passes with the same bindings have the same layout.
    VkDescriptorSetLayout layout(std::uint32_t pass) const { return passes_[pass].layout; }
    // The set of `pass` for frame `frame` in `slot`, its bindings brought up to date.
    VkDescriptorSet prepare(std::uint32_t pass, std::uint32_t slot, std::uint64_t frame, Physical& physical);
    // The uses of `resource` are written again in every set when next
    // prepared: after a rebind the same handle value may name another object.
    void forget(std::uint32_t resource);

private:
    struct PassSets {
        VkDescriptorSetLayout layout = VK_NULL_HANDLE;  // one of layouts_
        std::vector<VkDescriptorSet> sets;               // per slot
        std::vector<std::vector<std::uint64_t>> written;  // per slot, per use: the handle last written
    };
    void destroy();

    const VulkanFunctions& vk_;
    DeviceContext device_;
    const Graph& graph_;
    std::vector<PassSets> passes_;  // indexed like Graph::passes()
    std::vector<VkDescriptorSetLayout> layouts_;  // owned, each distinct set of bindings once
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
};

}  // namespace xilight::graph::detail
