// The window's swapchain: its images and views, acquired and presented one
// at a time, and created again when the window's size changes.
#pragma once

#include "gpu/context.hpp"

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include <optional>
#include <vector>

namespace xilight::view {

class Swapchain {
public:
    // prefer_srgb: an *_SRGB format when the surface has one (the hardware
    // encodes), else a UNORM format (the present pass encodes).
    Swapchain(const gpu::Context& context, VkSurfaceKHR surface, glm::uvec2 size, bool prefer_srgb);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // A new swapchain for the surface's current size; waits for the device to be idle first.
    void recreate(glm::uvec2 size);

    // The next image, after which `acquired` is signalled; nullopt when the
    // swapchain is out of date and must be recreated.
    std::optional<std::uint32_t> acquire(VkSemaphore acquired);
    // Presents `index` once `rendered(index)` is signalled; false when out of date or suboptimal.
    bool present(std::uint32_t index);

    VkImage image(std::uint32_t index) const { return images_.at(index); }
    VkImageView view(std::uint32_t index) const { return views_.at(index); }
    VkSemaphore rendered(std::uint32_t index) const { return rendered_.at(index); }
    VkFormat format() const { return format_; }
    bool is_srgb() const;
    bool can_copy() const { return can_copy_; }  // its images can be a copy's source (WindowCapture)
    glm::uvec2 size() const { return {extent_.width, extent_.height}; }

private:
    void create(glm::uvec2 size, VkSwapchainKHR old);
    void destroy_images();

    const gpu::Context& context_;
    VkSurfaceKHR surface_;
    bool prefer_srgb_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{0, 0};
    bool can_copy_ = false;
    std::vector<VkImage> images_;
    std::vector<VkImageView> views_;
    std::vector<VkSemaphore> rendered_;  // one per image: reused only once that image comes back
};

}  // namespace xilight::view
