// The engine side of the device programs: its own instance (validation and
// synchronization validation on, every warning and error counted), device,
// queue and the few helpers a test needs. Nothing here is the render graph.
#pragma once

#include "loader.hpp"

#include <xilight/graph/executable.hpp>

#include <cstdint>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace consumer {

// No Vulkan loader, no Vulkan 1.3 device or no validation layer: the program
// exits with skip_code, which the package test reports as skipped.
struct NoDevice : std::runtime_error {
    using std::runtime_error::runtime_error;
};
inline constexpr int skip_code = 77;

void check(VkResult result, const char* what);

class Device {
public:
    Device();
    ~Device();
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;

    xilight::graph::DeviceContext graph_device() const;
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    std::uint32_t queue_family() const { return family_; }
    const std::string& name() const { return name_; }
    std::uint32_t host_memory_type(std::uint32_t allowed) const;
    void submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const;

private:
    static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                      VkDebugUtilsMessageTypeFlagsEXT types,
                                                      const VkDebugUtilsMessengerCallbackDataEXT* data, void* self);
    void create();
    void release();
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    std::uint32_t family_ = 0;
    std::string name_;
};

// Warnings and errors the validation layers reported so far, over every
// Device of the process (counted until the last one is destroyed).
std::size_t validation_messages();

// A host-visible, coherent buffer the host reads after the GPU copied into it.
class HostBuffer {
public:
    HostBuffer(const Device& device, VkDeviceSize size);
    ~HostBuffer();
    HostBuffer(HostBuffer&& other) noexcept;
    HostBuffer(const HostBuffer&) = delete;
    HostBuffer& operator=(const HostBuffer&) = delete;
    VkBuffer buffer() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    const float* floats() const { return static_cast<const float*>(mapped_); }
    xilight::graph::ImportedBuffer import(const std::string& name) const;  // the graph makes it host-readable

private:
    VkDevice device_ = VK_NULL_HANDLE;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
};

// The push constants of every shader here: a vec4 and a float.
struct Params {
    float color[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    float value = 0.0f;
};

// A pipeline whose set 0 is the layout the graph made for its pass (or none).
class Pipeline {
public:
    static Pipeline compute(VkDevice device, std::span<const std::uint32_t> spirv, VkDescriptorSetLayout set_layout);
    // A fullscreen triangle (fullscreen.vert) shaded by `fragment` into one colour format.
    static Pipeline fullscreen(VkDevice device, std::span<const std::uint32_t> vertex,
                               std::span<const std::uint32_t> fragment, VkFormat format);
    ~Pipeline();
    Pipeline(Pipeline&& other) noexcept;
    Pipeline(const Pipeline&) = delete;
    Pipeline& operator=(const Pipeline&) = delete;
    // Binds it, its set and the push constants; graphics: viewport and scissor over `extent`.
    void bind(VkCommandBuffer cmd, VkDescriptorSet set, const Params& params, VkExtent2D extent = {}) const;

private:
    Pipeline(VkDevice device, VkPipelineBindPoint point, VkDescriptorSetLayout set_layout);
    VkDevice device_ = VK_NULL_HANDLE;
    VkPipelineBindPoint point_ = VK_PIPELINE_BIND_POINT_COMPUTE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
};

// A nearest-filtering, edge-clamping sampler.
class Sampler {
public:
    explicit Sampler(VkDevice device);
    ~Sampler();
    Sampler(const Sampler&) = delete;
    Sampler& operator=(const Sampler&) = delete;
    VkSampler get() const { return sampler_; }

private:
    VkDevice device_;
    VkSampler sampler_ = VK_NULL_HANDLE;
};

// Runs `program` on a fresh device: 0 when it returns true and the layers
// said nothing, skip_code without a device, 1 otherwise (with the reason).
int run(const char* name, const std::function<bool(Device&)>& program);

}  // namespace consumer
