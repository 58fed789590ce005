#include "view/swapchain.hpp"

#include <algorithm>

namespace xilight::view {
namespace {

using gpu::check;

bool srgb(VkFormat f) { return f == VK_FORMAT_B8G8R8A8_SRGB || f == VK_FORMAT_R8G8B8A8_SRGB; }
bool unorm(VkFormat f) { return f == VK_FORMAT_B8G8R8A8_UNORM || f == VK_FORMAT_R8G8B8A8_UNORM; }

VkSurfaceFormatKHR choose_format(VkPhysicalDevice device, VkSurfaceKHR surface, bool prefer_srgb) {
    std::uint32_t count = 0;
    check(vkGetPhysicalDeviceSurfaceFormatsKHR(device, surface, &count, nullptr), "listing the surface's formats");
    std::vector<VkSurfaceFormatKHR> formats(count);
    check(vkGetPhysicalDeviceSurfaceFormatsKHR(device, surface, &count, formats.data()), "listing the surface's formats");
    for (bool want_srgb : {prefer_srgb, !prefer_srgb}) {
        for (const VkSurfaceFormatKHR& f : formats) {
            if (f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR && (want_srgb ? srgb(f.format) : unorm(f.format))) {
                return f;
            }
        }
    }
    throw graph::VulkanError("finding an 8-bit RGBA sRGB or UNORM format for the window", VK_ERROR_FORMAT_NOT_SUPPORTED);
}

}  // namespace

Swapchain::Swapchain(const gpu::Context& context, VkSurfaceKHR surface, glm::uvec2 size, bool prefer_srgb)
    : context_(context), surface_(surface), prefer_srgb_(prefer_srgb) {
    create(size, VK_NULL_HANDLE);
}

Swapchain::~Swapchain() {
    vkDeviceWaitIdle(context_.device());
    destroy_images();
    vkDestroySwapchainKHR(context_.device(), swapchain_, nullptr);
}

bool Swapchain::is_srgb() const { return srgb(format_); }

void Swapchain::recreate(glm::uvec2 size) {
    vkDeviceWaitIdle(context_.device());
    destroy_images();
    const VkSwapchainKHR old = swapchain_;
    swapchain_ = VK_NULL_HANDLE;
    try {
        create(size, old);
    } catch (...) {
        vkDestroySwapchainKHR(context_.device(), old, nullptr);
        throw;
    }
    vkDestroySwapchainKHR(context_.device(), old, nullptr);
}

void Swapchain::create(glm::uvec2 size, VkSwapchainKHR old) {
    const VkDevice device = context_.device();
    VkSurfaceCapabilitiesKHR caps;
    check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physical_device(), surface_, &caps),
          "reading the surface's capabilities");
    const VkSurfaceFormatKHR format = choose_format(context_.physical_device(), surface_, prefer_srgb_);
    format_ = format.format;
    extent_ = caps.currentExtent;
    if (extent_.width == 0xFFFFFFFFu) {  // the surface takes the swapchain's size
        extent_ = {std::clamp(size.x, caps.minImageExtent.width, caps.maxImageExtent.width),
                   std::clamp(size.y, caps.minImageExtent.height, caps.maxImageExtent.height)};
    }
    std::uint32_t images = caps.minImageCount + 1;
    if (caps.maxImageCount > 0) images = std::min(images, caps.maxImageCount);
    const VkCompositeAlphaFlagBitsKHR alpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                                                  ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                                                  : VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;
    can_copy_ = caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    if (can_copy_) usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    const VkSwapchainCreateInfoKHR info{.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR,
                                        .surface = surface_,
                                        .minImageCount = images,
                                        .imageFormat = format.format,
                                        .imageColorSpace = format.colorSpace,
                                        .imageExtent = extent_,
                                        .imageArrayLayers = 1,
                                        .imageUsage = usage,
                                        .imageSharingMode = VK_SHARING_MODE_EXCLUSIVE,
                                        .preTransform = caps.currentTransform,
                                        .compositeAlpha = alpha,
                                        .presentMode = VK_PRESENT_MODE_FIFO_KHR,  // the one every surface has
                                        .clipped = VK_TRUE,
                                        .oldSwapchain = old};
    check(vkCreateSwapchainKHR(device, &info, nullptr, &swapchain_), "creating the swapchain");
    std::uint32_t count = 0;
    check(vkGetSwapchainImagesKHR(device, swapchain_, &count, nullptr), "listing the swapchain's images");
    images_.resize(count);
    check(vkGetSwapchainImagesKHR(device, swapchain_, &count, images_.data()), "listing the swapchain's images");
    for (VkImage image : images_) {
        const VkImageViewCreateInfo view{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                                         .image = image,
                                         .viewType = VK_IMAGE_VIEW_TYPE_2D,
                                         .format = format_,
                                         .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}};
        views_.push_back(VK_NULL_HANDLE);
        check(vkCreateImageView(device, &view, nullptr, &views_.back()), "creating a swapchain image view");
        const VkSemaphoreCreateInfo semaphore{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        rendered_.push_back(VK_NULL_HANDLE);
        check(vkCreateSemaphore(device, &semaphore, nullptr, &rendered_.back()), "creating a semaphore");
    }
}

void Swapchain::destroy_images() {
    for (VkImageView view : views_) vkDestroyImageView(context_.device(), view, nullptr);
    for (VkSemaphore s : rendered_) vkDestroySemaphore(context_.device(), s, nullptr);
    views_.clear();
    rendered_.clear();
    images_.clear();
}

std::optional<std::uint32_t> Swapchain::acquire(VkSemaphore acquired) {
    std::uint32_t index = 0;
    const VkResult result = vkAcquireNextImageKHR(context_.device(), swapchain_, UINT64_MAX, acquired, VK_NULL_HANDLE, &index);
    if (result == VK_ERROR_OUT_OF_DATE_KHR) return std::nullopt;
    if (result != VK_SUBOPTIMAL_KHR) check(result, "acquiring a swapchain image");
    return index;
}

bool Swapchain::present(std::uint32_t index) {
    const VkPresentInfoKHR info{.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR,
                                .waitSemaphoreCount = 1,
                                .pWaitSemaphores = &rendered_.at(index),
                                .swapchainCount = 1,
                                .pSwapchains = &swapchain_,
                                .pImageIndices = &index};
    const VkResult result = vkQueuePresentKHR(context_.queue(), &info);
    if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) return false;
    check(result, "presenting the frame");
    return true;
}

}  // namespace xilight::view
