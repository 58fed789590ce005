// Internal: the (mip level, layer) cells of an image that barriers and
// states are tracked per, numbered level-major; a buffer is one cell.
#pragma once

#include "xilight/graph/graph.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace xilight::graph::detail {

inline std::uint32_t cell_count(const ResourceDecl& res) {
    return res.is_image ? res.image.mip_levels * layer_count(res.image) : 1;
}

// Calls f(cell) for every cell of `range`, in order, without allocating.
template <typename F>
void for_each_cell(const ResourceDecl& res, const Subresources& range, F&& f) {
    // Buffers and single-subresource images (most of them) have one cell, whatever the range says.
    if (!res.is_image || (res.image.mip_levels == 1 && (res.image.array_layers == 1 || res.image.type == ImageType::image_3d))) {
        f(std::uint32_t{0});
        return;
    }
    const VkImageSubresourceRange r = resolve(res.image, range);
    const std::uint32_t layers = layer_count(res.image);
    for (std::uint32_t level = r.baseMipLevel; level < r.baseMipLevel + r.levelCount; ++level)
        for (std::uint32_t layer = r.baseArrayLayer; layer < r.baseArrayLayer + r.layerCount; ++layer)
            f(level * layers + layer);
}

inline std::vector<std::uint32_t> cells_of(const ResourceDecl& res, const Subresources& range) {
    if (!res.is_image) return {0};
    const VkImageSubresourceRange r = resolve(res.image, range);
    const std::uint32_t layers = layer_count(res.image);
    std::vector<std::uint32_t> cells;
    for (std::uint32_t level = r.baseMipLevel; level < r.baseMipLevel + r.levelCount; ++level)
        for (std::uint32_t layer = r.baseArrayLayer; layer < r.baseArrayLayer + r.layerCount; ++layer)
            cells.push_back(level * layers + layer);
    return cells;
}

inline VkExtent2D mip_extent(const ImageDesc& desc, std::uint32_t level) {
    return {std::max(desc.extent.width >> level, 1u), std::max(desc.extent.height >> level, 1u)};
}

}  // namespace xilight::graph::detail
