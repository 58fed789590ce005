// Internal: the Vulkan objects behind a compiled graph's resources. A
// transient exists once per frame in flight, a persistent resource once (twice
// with a history, the two copies swapping roles every frame), an import is the
// engine's. Views are made per part of an image that is used, on demand.
#pragma once

#include "xilight/graph/allocator.hpp"
#include "xilight/graph/executable.hpp"
#include "xilight/graph/plan.hpp"

#include <map>
#include <tuple>
#include <vector>

namespace xilight::graph::detail {

VkImageCreateInfo image_create_info(const ImageDesc& desc, VkImageUsageFlags usage);
VkBufferCreateInfo buffer_create_info(const BufferDesc& desc, VkBufferUsageFlags usage);

// One physical copy of a resource.
struct Copy {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;  // of the whole image (an import's own, or made here)
    VkBuffer buffer = VK_NULL_HANDLE;
    void* mapped = nullptr;             // host_write buffers
    TrackedState state;                 // persistent copies: the state the last frame left
};

class Physical {
public:
    Physical(const VulkanFunctions& vk, const DeviceContext& device, MemoryAllocator& allocator, const Graph& graph,
             const CompiledPlan& plan, std::uint32_t slots);
    ~Physical();
    Physical(const Physical&) = delete;
    Physical& operator=(const Physical&) = delete;

    // The copy of `resource` that frame `frame`, recorded into per-frame set `slot`, uses.
    const Copy& copy(std::uint32_t resource, std::uint32_t slot, std::uint64_t frame) const;
    // The view of a part of an image in that copy, made the first time it is asked for.
    VkImageView view(std::uint32_t resource, const Subresources& range, std::uint32_t slot, std::uint64_t frame);
    // Where that copy's synchronization state is kept across frames (null: not tracked).
    TrackedState* tracked(std::uint32_t resource, std::uint32_t slot, std::uint64_t frame);
    // The persistent copies that have never been used, and so hold nothing yet.
    std::vector<std::pair<std::uint32_t, Copy*>> unused_persistent_copies();

    // Swap the engine's handle behind an import before frame `frame` is
    // recorded. The views made of the old image are retired, not reused: the
    // engine may have destroyed it, and a new image can have the same handle
    // value. They are destroyed by collect() once no frame can use them.
    void rebind(std::uint32_t resource, VkImage image, VkImageView view, std::uint64_t frame);
    void rebind(std::uint32_t resource, VkBuffer buffer);
    // Before recording `frame`: destroys the retired views the frames still
    // on the GPU (the last `slots` - 1) cannot be using.
    void collect(std::uint64_t frame);
    VkDeviceSize allocated_bytes() const { return allocated_bytes_; }

private:
    std::uint32_t copy_index(std::uint32_t resource, std::uint32_t slot, std::uint64_t frame,
                             std::uint32_t& owner) const;
    void create_block(const MemoryBlock& block, std::uint32_t copies);
    // Each copy of a block: its resources created, the memory asked for, then each bound (and an image's view made).
    void create_image(std::uint32_t resource, Copy& copy, const std::string& suffix);
    void create_buffer(std::uint32_t resource, Copy& copy, const std::string& suffix);
    void bind(std::uint32_t resource, Copy& copy, const Allocation& memory, const std::string& suffix);
    // Creates a view of `range` of `image` (which belongs to `res`), caches and names it.
    VkImageView make_view(const ResourceDecl& res, VkImage image, const VkImageSubresourceRange& range,
                          const std::string& what, const std::string& debug_name);
    void name(VkObjectType type, std::uint64_t handle, const std::string& name) const;
    void destroy();

    const VulkanFunctions& vk_;
    DeviceContext device_;
    MemoryAllocator& allocator_;
    const Graph& graph_;
    const CompiledPlan& plan_;
    std::uint32_t slots_;
    std::vector<std::vector<Copy>> copies_;  // per resource; history resources use their persistent's
    std::vector<Allocation> allocations_;
    std::vector<VkImage> owned_images_;
    std::vector<VkBuffer> owned_buffers_;
    // Views of parts, and whole views the graph made, by image and range.
    std::map<std::tuple<VkImage, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t>, VkImageView> views_;
    struct Retired {
        VkImageView view;
        std::uint64_t last_frame;  // the last frame that may use it
    };
    std::vector<Retired> retired_;
    VkDeviceSize allocated_bytes_ = 0;
};

}  // namespace xilight::graph::detail
