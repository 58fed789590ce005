// Descriptions of the resources a graph manages, and the handles passes use.
#pragma once

#include "xilight/graph/usage.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace xilight::graph {

inline constexpr std::uint32_t invalid_index = std::numeric_limits<std::uint32_t>::max();

// A resource at one point of its history. Every write returns a handle with
// the next version; using an older version afterwards is an error. `graph`
// is the identity of the Graph that made the handle (0: none), so that a
// handle from one graph is refused by another.
struct ImageHandle {
    std::uint32_t index = invalid_index;
    std::uint32_t version = 0;
    std::uint32_t graph = 0;
    bool valid() const { return index != invalid_index; }
    friend bool operator==(const ImageHandle&, const ImageHandle&) = default;
};

struct BufferHandle {
    std::uint32_t index = invalid_index;
    std::uint32_t version = 0;
    std::uint32_t graph = 0;
    bool valid() const { return index != invalid_index; }
    friend bool operator==(const BufferHandle&, const BufferHandle&) = default;
};

// A pass of a graph, as add_pass returns it: what the pass's user keeps to
// find it again (its set layout, its timing) without its name.
struct PassHandle {
    std::uint32_t index = invalid_index;
    std::uint32_t graph = 0;
    bool valid() const { return index != invalid_index; }
    friend bool operator==(const PassHandle&, const PassHandle&) = default;
};

enum class ImageType {
    image_2d,        // one layer, or a 2D array when array_layers > 1
    image_2d_array,  // a 2D array even with one layer (shaders that take a count of layers)
    cube,      // array_layers a multiple of 6 (a cube array beyond 6); square extent
    image_3d,  // `depth` slices; one layer
};

inline constexpr std::uint32_t all_remaining = std::numeric_limits<std::uint32_t>::max();

// Mip levels and array layers of an image. The default is the whole image;
// counts of all_remaining reach to the last level or layer.
struct Subresources {
    std::uint32_t base_mip = 0;
    std::uint32_t mip_count = all_remaining;
    std::uint32_t base_layer = 0;
    std::uint32_t layer_count = all_remaining;

    static Subresources mip(std::uint32_t level) { return {level, 1, 0, all_remaining}; }
    static Subresources layer(std::uint32_t index) { return {0, all_remaining, index, 1}; }
    static Subresources single(std::uint32_t level, std::uint32_t layer) { return {level, 1, layer, 1}; }
    friend bool operator==(const Subresources&, const Subresources&) = default;
};

struct ImageDesc {
    std::string name;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{0, 0};
    std::uint32_t mip_levels = 1;
    std::uint32_t array_layers = 1;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    ImageType type = ImageType::image_2d;
    std::uint32_t depth = 1;            // image_3d only
    VkImageUsageFlags extra_usage = 0;  // added to what the declared uses need
    VkImageCreateFlags extra_flags = 0;  // added to what the type needs (CUBE_COMPATIBLE for cubes)
};

// Where the host touches a buffer. A host_write buffer lives in host-visible,
// coherent memory and is mapped; the engine fills it between recording a frame
// and submitting it (ExecutableGraph::host_memory), so version 0 is valid to read.
enum class HostAccess { none, write };

struct BufferDesc {
    std::string name;
    VkDeviceSize size = 0;
    HostAccess host = HostAccess::none;
    VkBufferUsageFlags extra_usage = 0;
};

// The synchronization state of an engine-owned resource kept by the engine
// between recordings, one entry per mip level and layer (level-major; one for
// a buffer). A graph that imports the resource with `tracked` pointing here
// starts from these states and writes back the states it leaves. Empty: never
// used (undefined contents). Share one between graphs that use the resource.
struct TrackedState {
    std::vector<ResourceState> subresources;
};

// An image the engine owns. Untracked, the graph moves it from `initial` to
// the state of its first use before every execution, and after the last use
// to `final` (when final.layout is not UNDEFINED; otherwise it stays as the
// last pass left it). Tracked, `initial` is ignored: the state comes from
// `*tracked` at each record().
struct ImportedImage {
    ImageDesc desc;
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;  // of the whole image; views of parts are made by the graph
    ResourceState initial;
    ResourceState final;
    TrackedState* tracked = nullptr;
};

struct ImportedBuffer {
    BufferDesc desc;
    VkBuffer buffer = VK_NULL_HANDLE;
    ResourceState initial;
    ResourceState final;  // stages == NONE: no barrier after the graph
    TrackedState* tracked = nullptr;
};

bool is_depth_format(VkFormat format);
bool has_stencil(VkFormat format);
VkImageAspectFlags aspect_of(VkFormat format);

// Layers as Vulkan counts them (a 3D image has one), and the resolved range.
std::uint32_t layer_count(const ImageDesc& desc);
VkImageSubresourceRange resolve(const ImageDesc& desc, const Subresources& range);
// The type of the view the graph makes of `range`: a view of every layer keeps
// the image's type (cube, array, 3D); a view of some layers is 2D for one and
// a 2D array for several.
VkImageViewType view_type(const ImageDesc& desc, const Subresources& range);

}  // namespace xilight::graph
