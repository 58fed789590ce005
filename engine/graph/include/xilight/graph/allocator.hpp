// Device memory for what the graph makes. The graph asks for one allocation
// per memory block (aliased transients share one) and binds its resources at
// the allocation's offset, so an engine can hand it out of its own heaps.
//
// The Vulkan Memory Allocator fits this interface (docs/rendergraph.md has
// the whole class):
//   allocate: for a request with an image or a buffer,
//             vmaAllocateMemoryForImage/ForBuffer with info.usage =
//             VMA_MEMORY_USAGE_AUTO_PREFER_DEVICE, or for a host_visible one
//             VMA_MEMORY_USAGE_AUTO_PREFER_HOST with
//             VMA_ALLOCATION_CREATE_HOST_ACCESS_SEQUENTIAL_WRITE_BIT |
//             VMA_ALLOCATION_CREATE_MAPPED_BIT. An aliased request has no
//             resource, which AUTO needs: vmaAllocateMemory with the
//             requirements, info.usage = VMA_MEMORY_USAGE_UNKNOWN and the
//             memory's property flags required or preferred. Then return
//             {result.deviceMemory, result.offset, result.pMappedData, allocation}.
//   free:     vmaFreeMemory(vma, static_cast<VmaAllocation>(allocation.user)).
#pragma once

#include "xilight/graph/vulkan_functions.hpp"

#include <vulkan/vulkan.h>

#include <memory>
#include <string>

namespace xilight::graph {

struct AllocationRequest {
    VkMemoryRequirements requirements{};
    bool host_visible = false;  // mapped, coherent host memory (host_write buffers); else device-local preferred
    std::string name;           // the resources that will live in it, for messages and debug tools
    // Several transients alias this memory: no one resource to allocate for,
    // and `requirements` are the union of theirs.
    bool aliased = false;
    // Otherwise the one image or buffer that will live in it, created and not
    // yet bound (VMA: vmaAllocateMemoryForImage or ...ForBuffer, which choose
    // the memory by its usage and may give it dedicated memory).
    VkImage image = VK_NULL_HANDLE;
    VkBuffer buffer = VK_NULL_HANDLE;
    // The usage of the images, and of the buffers, that will live in it, ORed.
    VkImageUsageFlags image_usage = 0;
    VkBufferUsageFlags buffer_usage = 0;
};

struct Allocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    void* mapped = nullptr;  // host_visible requests: the mapping of `offset`
    void* user = nullptr;    // the allocator's own handle, given back to free()
};

class MemoryAllocator {
public:
    virtual ~MemoryAllocator() = default;
    // Throws (VulkanError, or the engine's own exception) when it cannot.
    virtual Allocation allocate(const AllocationRequest& request) = 0;
    virtual void free(const Allocation& allocation) = 0;
};

// The default: one vkAllocateMemory (and vkMapMemory) per request, of the
// first device-local type allowed, or the first host-visible coherent one.
std::unique_ptr<MemoryAllocator> make_device_allocator(const VulkanFunctions& vk, VkPhysicalDevice physical_device,
                                                       VkDevice device, const VkAllocationCallbacks* callbacks);

}  // namespace xilight::graph
