// A 2D image in device-local memory with a view of all of it, for data the
// renderer keeps for its whole life (textures). The
// render graph imports what it must synchronise; the graph's own images are
// made by the graph.
#pragma once

#include "gpu/context.hpp"

namespace xilight::gpu {

class Image {
public:
    // `mip_levels` levels, the view covering them all.
    Image(const Context& context, VkFormat format, VkExtent2D extent, VkImageUsageFlags usage, const char* name,
          std::uint32_t mip_levels = 1);
    ~Image();
    Image(Image&& other) noexcept;
    Image& operator=(Image&&) = delete;
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    VkFormat format() const { return format_; }
    VkExtent2D extent() const { return extent_; }
    std::uint32_t mip_levels() const { return mip_levels_; }

private:
    void release();
    VkDevice device_;
    VkFormat format_;
    VkExtent2D extent_;
    std::uint32_t mip_levels_;
    VkImage image_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
};

}  // namespace xilight::gpu
