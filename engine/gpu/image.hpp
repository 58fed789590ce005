// A 2D image in device-local memory with a view of all of it, for data the
// renderer keeps for its whole life (the probes' depth moments). The render
// graph imports it; the graph's own images are made by the graph.
#pragma once

#include "gpu/context.hpp"

namespace xilight::gpu {

class Image {
public:
    Image(const Context& context, VkFormat format, VkExtent2D extent, VkImageUsageFlags usage, const char* name);
    ~Image();
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    VkFormat format() const { return format_; }
    VkExtent2D extent() const { return extent_; }

private:
    void release();
    VkDevice device_;
    VkFormat format_;
    VkExtent2D extent_;
    VkImage image_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
};

}  // namespace xilight::gpu
