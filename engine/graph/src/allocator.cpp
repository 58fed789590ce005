#include "xilight/graph/allocator.hpp"
#include "xilight/graph/executable.hpp"

namespace xilight::graph {
namespace {

class DeviceAllocator final : public MemoryAllocator {
public:
    DeviceAllocator(const VulkanFunctions& vk, VkPhysicalDevice physical, VkDevice device,
                    const VkAllocationCallbacks* callbacks)
        : vk_(vk), device_(device), callbacks_(callbacks) {
        vk_.vkGetPhysicalDeviceMemoryProperties(physical, &properties_);
    }

    Allocation allocate(const AllocationRequest& request) override {
        const std::uint32_t type = pick(request);
        const VkMemoryAllocateInfo info{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                                        .allocationSize = request.requirements.size,
                                        .memoryTypeIndex = type};
        Allocation allocation;
        const std::string what = "allocating " + std::to_string(request.requirements.size) +
                                 " bytes of device memory for " + request.name;
        if (const VkResult r = vk_.vkAllocateMemory(device_, &info, callbacks_, &allocation.memory); r != VK_SUCCESS) {
            throw VulkanError(what, r);
        }
        if (request.host_visible) {
            if (const VkResult r = vk_.vkMapMemory(device_, allocation.memory, 0, VK_WHOLE_SIZE, 0, &allocation.mapped);
                r != VK_SUCCESS) {
                vk_.vkFreeMemory(device_, allocation.memory, callbacks_);
                throw VulkanError("mapping the memory of " + request.name, r);
            }
        }
        return allocation;
    }

    void free(const Allocation& allocation) override {
        if (allocation.memory) vk_.vkFreeMemory(device_, allocation.memory, callbacks_);  // unmaps too
    }

private:
    std::uint32_t pick(const AllocationRequest& request) const {
        const VkMemoryPropertyFlags wanted =
            request.host_visible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                 : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
        const std::uint32_t allowed = request.requirements.memoryTypeBits;
        for (std::uint32_t i = 0; i < properties_.memoryTypeCount; ++i) {
            if ((allowed & (1u << i)) && (properties_.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
        }
        for (std::uint32_t i = 0; !request.host_visible && i < properties_.memoryTypeCount; ++i)
            if (allowed & (1u << i)) return i;
        throw VulkanError("choosing a memory type for " + request.name, VK_ERROR_OUT_OF_DEVICE_MEMORY);
    }

    const VulkanFunctions& vk_;
    VkDevice device_;
    const VkAllocationCallbacks* callbacks_;
    VkPhysicalDeviceMemoryProperties properties_{};
};

}  // namespace

std::unique_ptr<MemoryAllocator> make_device_allocator(const VulkanFunctions& vk, VkPhysicalDevice physical_device,
                                                       VkDevice device, const VkAllocationCallbacks* callbacks) {
    return std::make_unique<DeviceAllocator>(vk, physical_device, device, callbacks);
}

}  // namespace xilight::graph
