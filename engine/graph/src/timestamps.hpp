// Internal: one query pool per frame in flight, two timestamps per pass.
#pragma once

#include "xilight/graph/executable.hpp"

#include <optional>
#include <vector>

namespace xilight::graph::detail {

class Timestamps {
public:
    // Makes no pools when the queue family has no timestamps.
    Timestamps(const VulkanFunctions& vk, const DeviceContext& device, std::uint32_t passes, std::uint32_t slots);
    ~Timestamps();
    Timestamps(const Timestamps&) = delete;
    Timestamps& operator=(const Timestamps&) = delete;

    bool enabled() const { return !pools_.empty(); }
    void reset(VkCommandBuffer cmd, std::uint32_t slot) const;
    void write(VkCommandBuffer cmd, std::uint32_t slot, std::uint32_t query, VkPipelineStageFlags2 stage) const;
    // Milliseconds per pass of the frame last recorded in `slot`; nullopt
    // when not available yet and `wait` is false.
    std::optional<std::vector<double>> read(std::uint32_t slot, bool wait) const;

private:
    const VulkanFunctions& vk_;
    DeviceContext device_;
    std::uint32_t passes_;
    double period_ns_ = 1.0;
    std::vector<VkQueryPool> pools_;
};

}  // namespace xilight::graph::detail
