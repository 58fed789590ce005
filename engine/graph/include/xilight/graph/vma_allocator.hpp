// The Vulkan Memory Allocator as the graph's MemoryAllocator, for an engine
// that uses VMA: include <vk_mem_alloc.h> (with its implementation compiled
// once in the engine, as VMA asks) and then this header. Not part of the
// library's build: VMA is not its dependency. tests/gpu compiles it against a
// stand-in of VMA's interface.
//
//   VmaGraphAllocator memory(vma);
//   device_context.allocator = &memory;  // it must outlive the ExecutableGraph
#pragma once

#include "xilight/graph/allocator.hpp"
#include "xilight/graph/executable.hpp"  // VulkanError

#include <vk_mem_alloc.h>

namespace xilight::graph {

class VmaGraphAllocator final : public MemoryAllocator {
public:
    explicit VmaGraphAllocator(VmaAllocator vma) : vma_(vma) {}

    Allocation allocate(const AllocationRequest& request) override {
        VmaAllocationCreateInfo info{};
        if (request.host_visible) info.flags = VMA_ALLOCATION_CREATE_HOST_ACCESS_SEQUENTIAL_WRITE_BIT | VMA_ALLOCATION_CREATE_MAPPED_BIT;
        VmaAllocation allocation = nullptr;
        VmaAllocationInfo result{};
        VkResult r = VK_SUCCESS;
        if (request.image || request.buffer) {
            // AUTO chooses by the resource's usage, and may give it memory of its own.
            info.usage = request.host_visible ? VMA_MEMORY_USAGE_AUTO_PREFER_HOST : VMA_MEMORY_USAGE_AUTO_PREFER_DEVICE;
            r = request.image ? vmaAllocateMemoryForImage(vma_, request.image, &info, &allocation, &result)
                              : vmaAllocateMemoryForBuffer(vma_, request.buffer, &info, &allocation, &result);
        } else {
            // Aliased transients: no one resource for AUTO to judge, so the memory's properties say.
            info.usage = VMA_MEMORY_USAGE_UNKNOWN;
            info.requiredFlags = request.host_visible
                                     ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                     : 0;
            info.preferredFlags = request.host_visible ? 0 : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
            r = vmaAllocateMemory(vma_, &request.requirements, &info, &allocation, &result);
        }
        if (r != VK_SUCCESS) throw VulkanError("allocating " + request.name, r);
        return {result.deviceMemory, result.offset, result.pMappedData, allocation};
    }

    void free(const Allocation& allocation) override { vmaFreeMemory(vma_, static_cast<VmaAllocation>(allocation.user)); }

private:
    VmaAllocator vma_;
};

}  // namespace xilight::graph
