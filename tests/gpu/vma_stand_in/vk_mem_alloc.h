// A stand-in for the part of the Vulkan Memory Allocator's interface that
// xilight/graph/vma_allocator.hpp uses (VMA 3's names and meanings; Debian 12
// does not package VMA), so that the recipe is compiled and run here. It
// behaves as VMA does where the graph depends on it: AUTO usages need the
// image or buffer and fail plain vmaAllocateMemory with
// VK_ERROR_FEATURE_NOT_PRESENT; a resource's memory is chosen by its own
// requirements. One vkAllocateMemory per allocation; counts what was asked.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

enum VmaMemoryUsage {
    VMA_MEMORY_USAGE_UNKNOWN = 0,
    VMA_MEMORY_USAGE_AUTO = 7,
    VMA_MEMORY_USAGE_AUTO_PREFER_DEVICE = 8,
    VMA_MEMORY_USAGE_AUTO_PREFER_HOST = 9,
};
enum VmaAllocationCreateFlagBits : std::uint32_t {
    VMA_ALLOCATION_CREATE_MAPPED_BIT = 0x4,
    VMA_ALLOCATION_CREATE_HOST_ACCESS_SEQUENTIAL_WRITE_BIT = 0x400,
};
using VmaAllocationCreateFlags = std::uint32_t;

struct VmaAllocationCreateInfo {
    VmaAllocationCreateFlags flags;
    VmaMemoryUsage usage;
    VkMemoryPropertyFlags requiredFlags;
    VkMemoryPropertyFlags preferredFlags;
    std::uint32_t memoryTypeBits;
    void* pool;
    void* pUserData;
    float priority;
};
struct VmaAllocationInfo {
    std::uint32_t memoryType;
    VkDeviceMemory deviceMemory;
    VkDeviceSize offset;
    VkDeviceSize size;
    void* pMappedData;
    void* pUserData;
    const char* pName;
};

struct VmaAllocator_T {
    VkPhysicalDevice physical_device;
    VkDevice device;
    int for_images = 0, for_buffers = 0, by_requirements = 0, live = 0;
};
struct VmaAllocation_T {
    VkDeviceMemory memory;
};
using VmaAllocator = VmaAllocator_T*;
using VmaAllocation = VmaAllocation_T*;

namespace vma_stand_in {

inline bool is_auto(VmaMemoryUsage usage) {
    return usage == VMA_MEMORY_USAGE_AUTO || usage == VMA_MEMORY_USAGE_AUTO_PREFER_DEVICE ||
           usage == VMA_MEMORY_USAGE_AUTO_PREFER_HOST;
}

inline VkResult allocate(VmaAllocator vma, const VkMemoryRequirements& needs, VkMemoryPropertyFlags required,
                         VkMemoryPropertyFlags preferred, bool mapped, VmaAllocation* out, VmaAllocationInfo* info) {
    VkPhysicalDeviceMemoryProperties memory{};
    vkGetPhysicalDeviceMemoryProperties(vma->physical_device, &memory);
    std::uint32_t type = UINT32_MAX;
    for (int pass = 0; pass < 2 && type == UINT32_MAX; ++pass) {  // preferred and required first, then required
        const VkMemoryPropertyFlags want = pass == 0 ? required | preferred : required;
        for (std::uint32_t t = 0; t < memory.memoryTypeCount && type == UINT32_MAX; ++t) {
            if ((needs.memoryTypeBits & (1u << t)) && (memory.memoryTypes[t].propertyFlags & want) == want) type = t;
        }
    }
    if (type == UINT32_MAX) return VK_ERROR_FEATURE_NOT_PRESENT;
    const VkMemoryAllocateInfo allocate{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                                        .allocationSize = needs.size, .memoryTypeIndex = type};
    VkDeviceMemory device_memory = VK_NULL_HANDLE;
    if (const VkResult r = vkAllocateMemory(vma->device, &allocate, nullptr, &device_memory); r != VK_SUCCESS) return r;
    void* pointer = nullptr;
    if (mapped) vkMapMemory(vma->device, device_memory, 0, VK_WHOLE_SIZE, 0, &pointer);
    *out = new VmaAllocation_T{device_memory};
    *info = {type, device_memory, 0, needs.size, pointer, nullptr, nullptr};
    ++vma->live;
    return VK_SUCCESS;
}

// AUTO's choice for a resource: host-visible when it is to be written by the host.
inline VkResult allocate_auto(VmaAllocator vma, const VkMemoryRequirements& needs, const VmaAllocationCreateInfo& info,
                              VmaAllocation* out, VmaAllocationInfo* result) {
    const bool host = (info.flags & VMA_ALLOCATION_CREATE_HOST_ACCESS_SEQUENTIAL_WRITE_BIT) != 0;
    return allocate(vma, needs, host ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT : 0,
                    host ? 0 : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, (info.flags & VMA_ALLOCATION_CREATE_MAPPED_BIT) != 0,
                    out, result);
}

}  // namespace vma_stand_in

inline VkResult vmaAllocateMemory(VmaAllocator vma, const VkMemoryRequirements* needs,
                                  const VmaAllocationCreateInfo* info, VmaAllocation* out, VmaAllocationInfo* result) {
    if (vma_stand_in::is_auto(info->usage)) return VK_ERROR_FEATURE_NOT_PRESENT;  // VMA asserts, then fails so
    ++vma->by_requirements;
    return vma_stand_in::allocate(vma, *needs, info->requiredFlags, info->preferredFlags,
                                  (info->flags & VMA_ALLOCATION_CREATE_MAPPED_BIT) != 0, out, result);
}

inline VkResult vmaAllocateMemoryForImage(VmaAllocator vma, VkImage image, const VmaAllocationCreateInfo* info,
                                          VmaAllocation* out, VmaAllocationInfo* result) {
    VkMemoryRequirements needs{};
    vkGetImageMemoryRequirements(vma->device, image, &needs);
    ++vma->for_images;
    return vma_stand_in::allocate_auto(vma, needs, *info, out, result);
}

inline VkResult vmaAllocateMemoryForBuffer(VmaAllocator vma, VkBuffer buffer, const VmaAllocationCreateInfo* info,
                                           VmaAllocation* out, VmaAllocationInfo* result) {
    VkMemoryRequirements needs{};
    vkGetBufferMemoryRequirements(vma->device, buffer, &needs);
    ++vma->for_buffers;
    return vma_stand_in::allocate_auto(vma, needs, *info, out, result);
}

inline void vmaFreeMemory(VmaAllocator vma, VmaAllocation allocation) {
    if (!allocation) return;
    vkFreeMemory(vma->device, allocation->memory, nullptr);
    delete allocation;
    --vma->live;
}
