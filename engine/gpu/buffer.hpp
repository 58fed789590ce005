// A buffer in host-visible, coherent memory: vertex data, uniforms, samples
// and readbacks are all small enough that mapping beats staging here.
#pragma once

#include "gpu/context.hpp"

#include <cstring>
#include <span>

namespace xilight::gpu {

class Buffer {
public:
    Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage, const char* name);
    ~Buffer();
    Buffer(Buffer&& other) noexcept;
    Buffer& operator=(Buffer&&) = delete;
    Buffer(const Buffer&) = delete;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    void* mapped() const { return mapped_; }

    template <typename T>
    void upload(std::span<const T> data, VkDeviceSize offset = 0) {
        std::memcpy(static_cast<char*>(mapped_) + offset, data.data(), data.size_bytes());
    }

private:
    VkDevice device_ = VK_NULL_HANDLE;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
};

}  // namespace xilight::gpu
