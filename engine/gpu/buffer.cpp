#include "gpu/buffer.hpp"

#include <string>
#include <utility>

namespace xilight::gpu {

Buffer::Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage, const char* name)
    : device_(context.device()), size_(size) {
    const std::string what = std::string("creating buffer '") + name + "' (" + std::to_string(size) + " bytes)";
    const VkBufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                                  .size = size,
                                  .usage = usage,
                                  .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
    check(vkCreateBuffer(device_, &info, nullptr, &buffer_), what.c_str());
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device_, buffer_, &req);
    try {
        const VkMemoryAllocateInfo alloc{
            .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
            .allocationSize = req.size,
            .memoryTypeIndex = context.memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                                           VK_MEMORY_PROPERTY_HOST_COHERENT_BIT)};
        check(vkAllocateMemory(device_, &alloc, nullptr, &memory_), what.c_str());
        check(vkBindBufferMemory(device_, buffer_, memory_, 0), what.c_str());
        check(vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_), what.c_str());
    } catch (...) {
        if (memory_) vkFreeMemory(device_, memory_, nullptr);
        vkDestroyBuffer(device_, buffer_, nullptr);
        throw;
    }
}

Buffer::Buffer(Buffer&& other) noexcept
    : device_(other.device_),
      buffer_(std::exchange(other.buffer_, VK_NULL_HANDLE)),
      memory_(std::exchange(other.memory_, VK_NULL_HANDLE)),
      size_(other.size_),
      mapped_(std::exchange(other.mapped_, nullptr)) {}

Buffer::~Buffer() {
    if (memory_) vkFreeMemory(device_, memory_, nullptr);  // unmaps too
    if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
}

}  // namespace xilight::gpu
