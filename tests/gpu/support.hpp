// What the GPU tests share: a validated Vulkan context per test, and the
// pipeline, descriptor and image plumbing the render graph leaves to its user.
#pragma once

#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "xilight/graph/executable.hpp"
#include "xilight/graph/graph.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace xilight::gpu_tests {

// Each test gets a fresh context with validation and synchronization
// validation, is skipped when no Vulkan 1.3 device can be created, and fails
// in TearDown (after its own objects are gone) if the layers said anything.
class GraphGpuTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    gpu::Context& context() const { return *context_; }
    VkDevice device() const { return context_->device(); }
    graph::DeviceContext graph_device() const { return context_->graph_device(); }

private:
    std::unique_ptr<gpu::Context> context_;
};

// A Vulkan handle destroyed with its device-level vkDestroy* function.
template <typename Handle, auto destroy>
class Owned {
public:
    Owned() = default;
    Owned(VkDevice device, Handle handle) : device_(device), handle_(handle) {}
    ~Owned() { reset(); }
    Owned(Owned&& other) noexcept : device_(other.device_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
    Owned& operator=(Owned&& other) noexcept {
        reset();
        device_ = other.device_;
        handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
        return *this;
    }
    Handle get() const { return handle_; }

private:
    void reset() {
        if (handle_) destroy(device_, handle_, nullptr);
        handle_ = VK_NULL_HANDLE;
    }
    VkDevice device_ = VK_NULL_HANDLE;
    Handle handle_ = VK_NULL_HANDLE;
};

struct Pipeline {
    VkPipelineBindPoint bind_point = VK_PIPELINE_BIND_POINT_COMPUTE;
    Owned<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout> set_layout;
    Owned<VkPipelineLayout, vkDestroyPipelineLayout> layout;
    Owned<VkPipeline, vkDestroyPipeline> pipeline;
};

// Descriptor binding i of set 0 has type bindings[i]. Push constants are
// the Params block of the shaders (a vec4 and a float).
Pipeline compute_pipeline(VkDevice device, std::span<const std::uint32_t> spirv,
                          const std::vector<VkDescriptorType>& bindings);
// The same with set 0 a layout the graph made for the pass
// (ExecutableGraph::set_layout), which the pipeline does not own.
Pipeline compute_pipeline(VkDevice device, std::span<const std::uint32_t> spirv, VkDescriptorSetLayout graph_layout);

// The fullscreen triangle of fullscreen.vert, with `fragment` shading into
// the colour formats; no fragment shader and no colour formats: depth only.
// Depth test LESS with writes when depth_format is set.
struct GraphicsPipelineDesc {
    std::span<const std::uint32_t> fragment;
    std::vector<VkFormat> color_formats;
    VkFormat depth_format = VK_FORMAT_UNDEFINED;
    std::vector<VkDescriptorType> bindings;  // fragment stage
    VkDescriptorSetLayout graph_layout = VK_NULL_HANDLE;  // instead of `bindings`: the graph's, not owned
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};
Pipeline graphics_pipeline(VkDevice device, const GraphicsPipelineDesc& desc);

// The push constants of every test shader.
struct Params {
    float color[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    float depth = 0.0f;
};

// Binds the pipeline, its descriptor set and push constants; for graphics
// pipelines also sets viewport and scissor to `extent`.
void bind(VkCommandBuffer cmd, const Pipeline& pipeline, VkDescriptorSet set, const Params& params = {},
          VkExtent2D extent = {0, 0});

// Descriptor sets for the pipelines above, updated once the executable
// graph exists (transient views are created by ExecutableGraph).
class Descriptors {
public:
    explicit Descriptors(VkDevice device);
    VkDescriptorSet allocate(const Pipeline& pipeline);
    // Image layouts as the graph leaves them: sampled READ_ONLY_OPTIMAL, storage GENERAL.
    void sampled(VkDescriptorSet set, std::uint32_t binding, VkImageView view) const;
    void storage_image(VkDescriptorSet set, std::uint32_t binding, VkImageView view) const;
    void storage_buffer(VkDescriptorSet set, std::uint32_t binding, VkBuffer buffer) const;

private:
    VkDevice device_;
    Owned<VkDescriptorPool, vkDestroyDescriptorPool> pool_;
    Owned<VkSampler, vkDestroySampler> nearest_;
};

// An image the engine owns (not a graph transient), in device-local memory,
// with a view of all its layers.
class Image {
public:
    Image(const gpu::Context& context, VkFormat format, VkExtent2D extent, VkImageUsageFlags usage,
          std::uint32_t layers = 1);
    VkImage image() const { return image_.get(); }
    VkImageView view() const { return view_.get(); }

private:
    Owned<VkImage, vkDestroyImage> image_;
    Owned<VkDeviceMemory, vkFreeMemory> memory_;
    Owned<VkImageView, vkDestroyImageView> view_;
};

// Outside any graph: UNDEFINED -> TRANSFER_DST_OPTIMAL, then a clear to
// `value`, which leaves the image in state_after(Usage::transfer_dst).
void clear_outside_the_graph(const gpu::Context& context, const Image& image, float value);

// RGBA32F texels after add_coords.comp ran `times` times on an image that held `initial`:
// initial + times * (x, y, 0, 1).
void expect_coordinates_added(const std::vector<float>& texels, VkExtent2D extent, float initial, float times = 1.0f);

// A command buffer recorded once and submitted as often as wanted.
class ReusableCommands {
public:
    explicit ReusableCommands(const gpu::Context& context);
    void record(const std::function<void(VkCommandBuffer)>& commands);
    void submit_and_wait();

private:
    const gpu::Context& context_;
    Owned<VkCommandPool, vkDestroyCommandPool> pool_;
    Owned<VkFence, vkDestroyFence> fence_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;  // freed with the pool
};

// A nearest-filtering, clamping sampler, for descriptors the graph writes.
Owned<VkSampler, vkDestroySampler> nearest_sampler(VkDevice device);

void dispatch_over(VkCommandBuffer cmd, VkExtent2D extent);  // 8x8 workgroups covering `extent`
void draw_fullscreen(VkCommandBuffer cmd);

// Copies mip 0 of a colour image, in TRANSFER_SRC_OPTIMAL, into `buffer`,
// tightly packed: `layers` layers (or `depth` slices of a 3D image), layer by layer.
void copy_image_to_buffer(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, VkBuffer buffer,
                          std::uint32_t layers = 1, std::uint32_t depth = 1);
// Makes transfer writes to `buffer` visible to the host (after a test's own copy).
void transfer_to_host_barrier(VkCommandBuffer cmd, VkBuffer buffer);

// A host-visible readback buffer, and its contents as floats.
gpu::Buffer readback_buffer(const gpu::Context& context, VkDeviceSize size, const char* name);
std::vector<float> floats(const gpu::Buffer& buffer);

// A transfer pass 'copy_out' that copies mip 0 of `image` (`layers` layers,
// or `depth` slices), or all of `buffer`, into `readback`, which it overwrites
// (`readback` becomes the version it makes).
void add_copy_out(graph::Graph& graph, graph::ImageHandle image, graph::BufferHandle& readback, VkExtent2D extent,
                  std::uint32_t layers = 1, std::uint32_t depth = 1);
void add_copy_out(graph::Graph& graph, graph::BufferHandle buffer, graph::BufferHandle& readback, VkDeviceSize bytes);

// Imports `buffer` whole; the graph leaves it ready for the host to read
// (final host_read). `initial`: its state before each execution.
graph::BufferHandle import_readback(graph::Graph& graph, const gpu::Buffer& buffer, const std::string& name,
                                    const graph::ResourceState& initial = {});

}  // namespace xilight::gpu_tests
