// Descriptions of the resources a graph manages, and the handles passes use.
#pragma once

#include "xilight/graph/usage.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <limits>
#include <string>

namespace xilight::graph {

inline constexpr std::uint32_t invalid_index = std::numeric_limits<std::uint32_t>::max();

// A resource at one point of its history. Every write returns a handle with
// the next version; using an older version afterwards is an error.
struct ImageHandle {
    std::uint32_t index = invalid_index;
    std::uint32_t version = 0;
    bool valid() const { return index != invalid_index; }
    friend bool operator==(const ImageHandle&, const ImageHandle&) = default;
};

struct BufferHandle {
    std::uint32_t index = invalid_index;
    std::uint32_t version = 0;
    bool valid() const { return index != invalid_index; }
    friend bool operator==(const BufferHandle&, const BufferHandle&) = default;
};

struct ImageDesc {
    std::string name;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{0, 0};
    std::uint32_t mip_levels = 1;
    std::uint32_t array_layers = 1;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

struct BufferDesc {
    std::string name;
    VkDeviceSize size = 0;
};

// An image the engine owns. The graph moves it from `initial` to the state
// of its first use, and after the last use to `final` (when final.layout is
// not UNDEFINED; otherwise it stays as the last pass left it).
struct ImportedImage {
    ImageDesc desc;
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    ResourceState initial;
    ResourceState final;
};

struct ImportedBuffer {
    BufferDesc desc;
    VkBuffer buffer = VK_NULL_HANDLE;
    ResourceState initial;
    ResourceState final;  // stages == NONE: no barrier after the graph
};

bool is_depth_format(VkFormat format);
bool has_stencil(VkFormat format);
VkImageAspectFlags aspect_of(VkFormat format);

}  // namespace xilight::graph
