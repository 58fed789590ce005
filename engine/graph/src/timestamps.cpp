#include "timestamps.hpp"

#include <string>

namespace xilight::graph::detail {

Timestamps::Timestamps(const VulkanFunctions& vk, const DeviceContext& device, std::uint32_t passes,
                       std::uint32_t slots)
    : vk_(vk), device_(device), passes_(passes) {
    std::uint32_t family_count = 0;
    vk.vkGetPhysicalDeviceQueueFamilyProperties(device.physical_device, &family_count, nullptr);
    std::vector<VkQueueFamilyProperties> families(family_count);
    vk.vkGetPhysicalDeviceQueueFamilyProperties(device.physical_device, &family_count, families.data());
    if (device.queue_family >= family_count || families[device.queue_family].timestampValidBits == 0 || passes == 0) {
        return;
    }
    VkPhysicalDeviceProperties props;
    vk.vkGetPhysicalDeviceProperties(device.physical_device, &props);
    period_ns_ = props.limits.timestampPeriod;
    const VkQueryPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
                                     .queryType = VK_QUERY_TYPE_TIMESTAMP,
                                     .queryCount = 2 * passes};
    for (std::uint32_t s = 0; s < slots; ++s) {
        VkQueryPool pool = VK_NULL_HANDLE;
        if (const VkResult r = vk.vkCreateQueryPool(device.device, &info, device.allocation_callbacks, &pool); r != VK_SUCCESS) {
            for (VkQueryPool made : pools_) vk.vkDestroyQueryPool(device.device, made, device.allocation_callbacks);
            pools_.clear();
            throw VulkanError("creating the query pool of the pass timings", r);
        }
        pools_.push_back(pool);
        if (vk.vkSetDebugUtilsObjectNameEXT) {
            const std::string name = "xilight graph timestamps [frame " + std::to_string(s) + "]";
            const VkDebugUtilsObjectNameInfoEXT n{.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT,
                                                  .objectType = VK_OBJECT_TYPE_QUERY_POOL,
                                                  .objectHandle = reinterpret_cast<std::uint64_t>(pool),
                                                  .pObjectName = name.c_str()};
            vk.vkSetDebugUtilsObjectNameEXT(device.device, &n);
        }
    }
}

Timestamps::~Timestamps() {
    for (VkQueryPool pool : pools_) vk_.vkDestroyQueryPool(device_.device, pool, device_.allocation_callbacks);
    pools_.clear();
}

void Timestamps::reset(VkCommandBuffer cmd, std::uint32_t slot) const {
    vk_.vkCmdResetQueryPool(cmd, pools_[slot], 0, 2 * passes_);
}

void Timestamps::write(VkCommandBuffer cmd, std::uint32_t slot, std::uint32_t query, VkPipelineStageFlags2 stage) const {
    vk_.vkCmdWriteTimestamp2(cmd, stage, pools_[slot], query);
}

std::optional<std::vector<double>> Timestamps::read(std::uint32_t slot, bool wait) const {
    std::vector<std::uint64_t> ticks(2 * passes_);
    const VkResult r = vk_.vkGetQueryPoolResults(device_.device, pools_[slot], 0, 2 * passes_,
                                                 ticks.size() * sizeof(std::uint64_t), ticks.data(),
                                                 sizeof(std::uint64_t),
                                                 VK_QUERY_RESULT_64_BIT | (wait ? VK_QUERY_RESULT_WAIT_BIT : 0));
    if (r == VK_NOT_READY) return std::nullopt;
    if (r != VK_SUCCESS) throw VulkanError("reading the pass timings", r);
    std::vector<double> ms(passes_);
    for (std::uint32_t i = 0; i < passes_; ++i) {
        ms[i] = static_cast<double>(ticks[2 * i + 1] - ticks[2 * i]) * period_ns_ * 1e-6;
    }
    return ms;
}

}  // namespace xilight::graph::detail
