// The Vulkan instance, device and queue everything else runs on, with the
// validation layers (and synchronization validation) when asked for.
#pragma once

#include "xilight/graph/executable.hpp"

#include <vulkan/vulkan.h>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace xilight::gpu {

struct ContextOptions {
    bool validation = false;  // VK_LAYER_KHRONOS_validation with synchronization validation
    // Which device: empty = the first discrete or integrated GPU, else the
    // first device (lavapipe on a machine without a GPU). A number picks by
    // index, anything else the first device whose name contains it.
    std::string device;
    std::vector<const char*> instance_extensions;  // e.g. what GLFW needs for a window
    std::vector<const char*> device_extensions;    // e.g. VK_KHR_swapchain
};

class Context {
public:
    explicit Context(const ContextOptions& options);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physical_device() const { return physical_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    std::uint32_t queue_family() const { return queue_family_; }
    graph::DeviceContext graph_device() const;

    const std::string& device_name() const { return device_name_; }
    const std::string& driver_info() const { return driver_info_; }
    std::uint32_t max_image_dimension() const { return max_image_dimension_; }
    // Sample counts the device renders to both a colour (float) and a depth
    // attachment with: framebufferColorSampleCounts & framebufferDepthSampleCounts.
    VkSampleCountFlags framebuffer_sample_counts() const { return framebuffer_sample_counts_; }

    // Warnings and errors the validation layers reported so far.
    std::size_t validation_messages() const { return messages_.load(); }

    // Records one command buffer with `record`, then submits it `submissions`
    // times, waiting for each to finish and calling `after_each` (record
    // once, execute many).
    void submit_and_wait(const std::function<void(VkCommandBuffer)>& record, std::uint32_t submissions = 1,
                         const std::function<void()>& after_each = {}) const;

    // Index of a memory type with all of `properties` among `allowed`.
    std::uint32_t memory_type(std::uint32_t allowed, VkMemoryPropertyFlags properties) const;

    static std::vector<std::string> list_devices();  // "index: name (type)", for --device help

private:
    static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                      VkDebugUtilsMessageTypeFlagsEXT types,
                                                      const VkDebugUtilsMessengerCallbackDataEXT* data, void* self);
    void create_instance(const ContextOptions& options);
    void pick_device(const std::string& preference);
    void create_device(const ContextOptions& options);
    void release();

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    std::uint32_t queue_family_ = 0;
    bool debug_utils_ = false;
    std::string device_name_;
    std::string driver_info_;
    std::uint32_t max_image_dimension_ = 0;
    VkSampleCountFlags framebuffer_sample_counts_ = VK_SAMPLE_COUNT_1_BIT;
    std::atomic<std::size_t> messages_{0};
};

// Throws graph::VulkanError naming what was being done when `result` fails.
void check(VkResult result, const char* what_was_done);

}  // namespace xilight::gpu
