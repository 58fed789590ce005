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
