#include "gpu/image.hpp"

#include <string>
#include <utility>

namespace xilight::gpu {

Image::Image(const Context& context, VkFormat format, VkExtent2D extent, VkImageUsageFlags usage, const char* name,
             std::uint32_t mip_levels)
    : device_(context.device()), format_(format), extent_(extent), mip_levels_(mip_levels) {
    const std::string what = std::string("creating image '") + name + "' (" + std::to_string(extent.width) + "x" +
                             std::to_string(extent.height) +
                             (mip_levels > 1 ? ", " + std::to_string(mip_levels) + " levels)" : std::string(")"));
    const VkImageCreateInfo info{.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
                                 .imageType = VK_IMAGE_TYPE_2D,
                                 .format = format,
                                 .extent = {extent.width, extent.height, 1},
                                 .mipLevels = mip_levels,
                                 .arrayLayers = 1,
                                 .samples = VK_SAMPLE_COUNT_1_BIT,
                                 .tiling = VK_IMAGE_TILING_OPTIMAL,
                                 .usage = usage,
                                 .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
                                 .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED};
    try {
        check(vkCreateImage(device_, &info, nullptr, &image_), what.c_str());
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(device_, image_, &req);
        const VkMemoryAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                                         .allocationSize = req.size,
                                         .memoryTypeIndex = context.memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)};
        check(vkAllocateMemory(device_, &alloc, nullptr, &memory_), what.c_str());
        check(vkBindImageMemory(device_, image_, memory_, 0), what.c_str());
        const VkImageViewCreateInfo view{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                                         .image = image_,
                                         .viewType = VK_IMAGE_VIEW_TYPE_2D,
                                         .format = format,
                                         .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, mip_levels, 0, 1}};
        check(vkCreateImageView(device_, &view, nullptr, &view_), what.c_str());
    } catch (...) {
        release();
        throw;
    }
}

Image::Image(Image&& other) noexcept
    : device_(other.device_),
      format_(other.format_),
      extent_(other.extent_),
      mip_levels_(other.mip_levels_),
      image_(std::exchange(other.image_, VK_NULL_HANDLE)),
      memory_(std::exchange(other.memory_, VK_NULL_HANDLE)),
      view_(std::exchange(other.view_, VK_NULL_HANDLE)) {}

Image::~Image() { release(); }

void Image::release() {
    if (view_) vkDestroyImageView(device_, view_, nullptr);
    if (image_) vkDestroyImage(device_, image_, nullptr);
    if (memory_) vkFreeMemory(device_, memory_, nullptr);
    view_ = VK_NULL_HANDLE;
    image_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
}

}  // namespace xilight::gpu
