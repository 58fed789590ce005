#include "physical.hpp"

#include "subresources.hpp"

#include <string>

namespace xilight::graph::detail {
namespace {

void check(VkResult result, const std::string& what) {
    if (result != VK_SUCCESS) throw VulkanError(what, result);
}

// Usages that need (and allow) an image view; transfers work on the image itself.
constexpr VkImageUsageFlags view_usages = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                          VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;

Subresources part_of(const VkImageSubresourceRange& range) {
    return {range.baseMipLevel, range.levelCount, range.baseArrayLayer, range.layerCount};
}

}  // namespace

VkImageCreateInfo image_create_info(const ImageDesc& desc, VkImageUsageFlags usage) {
    const bool cube = desc.type == ImageType::cube;
    return {.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
            .flags = desc.extra_flags | (cube ? VkImageCreateFlags{VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT} : VkImageCreateFlags{0}),
            .imageType = desc.type == ImageType::image_3d ? VK_IMAGE_TYPE_3D : VK_IMAGE_TYPE_2D,
            .format = desc.format,
            .extent = {desc.extent.width, desc.extent.height, desc.type == ImageType::image_3d ? desc.depth : 1u},
            .mipLevels = desc.mip_levels,
            .arrayLayers = layer_count(desc),
            .samples = desc.samples,
            .tiling = VK_IMAGE_TILING_OPTIMAL,
            .usage = usage,
            .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
            .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED};
}

VkBufferCreateInfo buffer_create_info(const BufferDesc& desc, VkBufferUsageFlags usage) {
    return {.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
            .size = desc.size,
            .usage = usage,
            .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
}

Physical::Physical(const VulkanFunctions& vk, const DeviceContext& device, MemoryAllocator& allocator,
                   const Graph& graph, const CompiledPlan& plan, std::uint32_t slots)
    : vk_(vk), device_(device), allocator_(allocator), graph_(graph), plan_(plan), slots_(slots) {
    const auto& decls = graph.resources();
    copies_.resize(decls.size());
    try {
        for (std::uint32_t r = 0; r < decls.size(); ++r) {
            if (!decls[r].imported()) continue;
            copies_[r].push_back({.image = decls[r].external_image, .view = decls[r].external_view,
                                  .buffer = decls[r].external_buffer});
        }
        for (const MemoryBlock& block : plan.blocks) {
            const ResourceDecl& first = decls[block.resources.front()];
            const std::uint32_t copies = first.lifetime == Lifetime::persistent
                                             ? (first.history != invalid_index ? 2u : 1u)
                                             : slots;
            create_block(block, copies);
        }
    } catch (...) {
        destroy();
        throw;
    }
}

Physical::~Physical() { destroy(); }

void Physical::destroy() {
    const VkAllocationCallbacks* callbacks = device_.allocation_callbacks;
    for (const auto& [key, view] : views_) vk_.vkDestroyImageView(device_.device, view, callbacks);
    views_.clear();
    for (const Retired& r : retired_) vk_.vkDestroyImageView(device_.device, r.view, callbacks);
    retired_.clear();
    for (VkImage image : owned_images_) vk_.vkDestroyImage(device_.device, image, callbacks);
    owned_images_.clear();
    for (VkBuffer buffer : owned_buffers_) vk_.vkDestroyBuffer(device_.device, buffer, callbacks);
    owned_buffers_.clear();
    for (const Allocation& a : allocations_) allocator_.free(a);
    allocations_.clear();
}

void Physical::name(VkObjectType type, std::uint64_t handle, const std::string& name) const {
    if (!vk_.vkSetDebugUtilsObjectNameEXT) return;
    const VkDebugUtilsObjectNameInfoEXT info{.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT,
                                             .objectType = type, .objectHandle = handle, .pObjectName = name.c_str()};
    vk_.vkSetDebugUtilsObjectNameEXT(device_.device, &info);
}

void Physical::create_block(const MemoryBlock& block, std::uint32_t copies) {
    const auto& decls = graph_.resources();
    std::string names;
    for (std::uint32_t r : block.resources) names += (names.empty() ? "'" : ", '") + decls[r].name() + "'";
    for (std::uint32_t c = 0; c < copies; ++c) {
        const bool per_frame = decls[block.resources.front()].lifetime == Lifetime::transient;
        const std::string suffix = copies == 1 ? "" : (per_frame ? " [frame " : " [copy ") + std::to_string(c) + "]";
        // The resources first, so that the allocator sees what the memory is for (VMA chooses by it).
        for (std::uint32_t r : block.resources) {
            if (copies_[r].size() < copies) copies_[r].resize(copies);
            if (decls[r].is_image) create_image(r, copies_[r][c], suffix);
            else create_buffer(r, copies_[r][c], suffix);
        }
        AllocationRequest request{.requirements = {block.size, block.alignment, block.memory_type_bits},
                                  .host_visible = block.host_visible,
                                  .name = "the render graph's " + names + suffix,
                                  .aliased = block.resources.size() > 1};
        for (std::uint32_t r : block.resources) {
            if (decls[r].is_image) request.image_usage |= plan_.resources[r].image_usage;
            else request.buffer_usage |= plan_.resources[r].buffer_usage;
        }
        if (!request.aliased) {
            request.image = copies_[block.resources.front()][c].image;
            request.buffer = copies_[block.resources.front()][c].buffer;
        }
        allocations_.push_back(allocator_.allocate(request));
        const Allocation& memory = allocations_.back();
        allocated_bytes_ += block.size;
        name(VK_OBJECT_TYPE_DEVICE_MEMORY, reinterpret_cast<std::uint64_t>(memory.memory), "xilight graph: " + names + suffix);
        for (std::uint32_t r : block.resources) bind(r, copies_[r][c], memory, suffix);
    }
}

void Physical::create_image(std::uint32_t r, Copy& copy, const std::string& suffix) {
    const ResourceDecl& res = graph_.resources()[r];
    const std::string what = "creating image '" + res.name() + "'" + suffix + " of the render graph";
    const VkImageCreateInfo info = image_create_info(res.image, plan_.resources[r].image_usage);
    check(vk_.vkCreateImage(device_.device, &info, device_.allocation_callbacks, &copy.image), what);
    owned_images_.push_back(copy.image);
    name(VK_OBJECT_TYPE_IMAGE, reinterpret_cast<std::uint64_t>(copy.image), res.name() + suffix);
}

void Physical::create_buffer(std::uint32_t r, Copy& copy, const std::string& suffix) {
    const ResourceDecl& res = graph_.resources()[r];
    const std::string what = "creating buffer '" + res.name() + "'" + suffix + " of the render graph";
    const VkBufferCreateInfo info = buffer_create_info(res.buffer, plan_.resources[r].buffer_usage);
    check(vk_.vkCreateBuffer(device_.device, &info, device_.allocation_callbacks, &copy.buffer), what);
    owned_buffers_.push_back(copy.buffer);
    name(VK_OBJECT_TYPE_BUFFER, reinterpret_cast<std::uint64_t>(copy.buffer), res.name() + suffix);
}

void Physical::bind(std::uint32_t r, Copy& copy, const Allocation& memory, const std::string& suffix) {
    const ResourceDecl& res = graph_.resources()[r];
    if (!res.is_image) {
        check(vk_.vkBindBufferMemory(device_.device, copy.buffer, memory.memory, memory.offset),
              "binding buffer '" + res.name() + "'" + suffix + " of the render graph");
        copy.mapped = memory.mapped;
        return;
    }
    const std::string what = "binding image '" + res.name() + "'" + suffix + " of the render graph";
    check(vk_.vkBindImageMemory(device_.device, copy.image, memory.memory, memory.offset), what);
    // An image only transfers touch cannot have a view (VUID-VkImageViewCreateInfo-image-04441).
    if ((plan_.resources[r].image_usage & view_usages) == 0) return;
    const VkImageSubresourceRange whole = resolve(res.image, Subresources{});
    copy.view = make_view(res, copy.image, whole, what, res.name() + suffix);
}

VkImageView Physical::make_view(const ResourceDecl& res, VkImage image, const VkImageSubresourceRange& range,
                                const std::string& what, const std::string& debug_name) {
    const VkImageViewCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
        .image = image,
        .viewType = view_type(res.image, part_of(range)),
        .format = res.image.format,
        // Views of depth images see the depth aspect only, which is what sampling wants.
        .subresourceRange = {is_depth_format(res.image.format) ? VkImageAspectFlags{VK_IMAGE_ASPECT_DEPTH_BIT}
                                                               : VkImageAspectFlags{VK_IMAGE_ASPECT_COLOR_BIT},
                             range.baseMipLevel, range.levelCount, range.baseArrayLayer, range.layerCount}};
    VkImageView view = VK_NULL_HANDLE;
    check(vk_.vkCreateImageView(device_.device, &info, device_.allocation_callbacks, &view), what);
    views_[{image, range.baseMipLevel, range.levelCount, range.baseArrayLayer, range.layerCount}] = view;
    name(VK_OBJECT_TYPE_IMAGE_VIEW, reinterpret_cast<std::uint64_t>(view), debug_name);
    return view;
}

std::uint32_t Physical::copy_index(std::uint32_t resource, std::uint32_t slot, std::uint64_t frame,
                                   std::uint32_t& owner) const {
    const ResourceDecl& res = graph_.resources()[resource];
    owner = resource;
    switch (res.lifetime) {
    case Lifetime::transient: return slot;
    case Lifetime::imported: return 0;
    case Lifetime::persistent: return res.history == invalid_index ? 0 : static_cast<std::uint32_t>(frame % 2);
    case Lifetime::history: owner = res.history_of; return static_cast<std::uint32_t>((frame + 1) % 2);
    }
    return 0;
}

const Copy& Physical::copy(std::uint32_t resource, std::uint32_t slot, std::uint64_t frame) const {
    std::uint32_t owner = resource;
    const std::uint32_t index = copy_index(resource, slot, frame, owner);
    if (index >= copies_[owner].size()) {
        static const Copy none;  // a resource no kept pass uses
        return none;
    }
    return copies_[owner][index];
}

VkImageView Physical::view(std::uint32_t resource, const Subresources& part, std::uint32_t slot, std::uint64_t frame) {
    const ResourceDecl& res = graph_.resources()[resource];
    const Copy& c = copy(resource, slot, frame);
    const VkImageSubresourceRange range = resolve(res.image, part);
    const bool whole = range.baseMipLevel == 0 && range.levelCount == res.image.mip_levels &&
                       range.baseArrayLayer == 0 && range.layerCount == layer_count(res.image);
    if (whole && c.view) return c.view;
    // An image only transfers touch has no view.
    if (!c.image || (!res.imported() && (plan_.resources[resource].image_usage & view_usages) == 0)) return VK_NULL_HANDLE;
    const auto key = std::tuple{c.image, range.baseMipLevel, range.levelCount, range.baseArrayLayer, range.layerCount};
    if (auto it = views_.find(key); it != views_.end()) return it->second;
    return make_view(res, c.image, range, "creating a view of part of image '" + res.name() + "'",
                     res.name() + " mips " + std::to_string(range.baseMipLevel) + "+" + std::to_string(range.levelCount) +
                         " layers " + std::to_string(range.baseArrayLayer) + "+" + std::to_string(range.layerCount));
}

TrackedState* Physical::tracked(std::uint32_t resource, std::uint32_t slot, std::uint64_t frame) {
    const ResourceDecl& res = graph_.resources()[resource];
    if (res.imported()) {
        if (res.tracked && res.tracked->subresources.size() < cell_count(res)) {
            res.tracked->subresources.resize(cell_count(res));  // the engine's: never used before
        }
        return res.tracked;
    }
    if (!res.persistent()) return nullptr;
    std::uint32_t owner = resource;
    const std::uint32_t index = copy_index(resource, slot, frame, owner);
    if (index >= copies_[owner].size()) return nullptr;
    TrackedState& state = copies_[owner][index].state;
    state.subresources.resize(cell_count(res));
    return &state;
}

std::vector<std::pair<std::uint32_t, Copy*>> Physical::unused_persistent_copies() {
    std::vector<std::pair<std::uint32_t, Copy*>> result;
    for (std::uint32_t r = 0; r < copies_.size(); ++r) {
        if (graph_.resources()[r].lifetime != Lifetime::persistent) continue;
        for (Copy& c : copies_[r])
            if (c.state.subresources.empty()) result.emplace_back(r, &c);
    }
    return result;
}

void Physical::rebind(std::uint32_t resource, VkImage image, VkImageView view, std::uint64_t frame) {
    Copy& copy = copies_.at(resource).at(0);
    // Every view of the image bound until now, even when the new handle is
    // the same value: the engine may have destroyed and recreated it.
    for (auto it = views_.begin(); it != views_.end();) {
        if (std::get<0>(it->first) != copy.image) {
            ++it;
            continue;
        }
        retired_.push_back({it->second, frame == 0 ? 0 : frame - 1});
        it = views_.erase(it);
    }
    copy.image = image;
    copy.view = view;
}

void Physical::collect(std::uint64_t frame) {
    // Recording frame `frame` means frame - slots has finished (the
    // contract of ExecutableGraph::record), and every frame before it.
    std::erase_if(retired_, [&](const Retired& r) {
        if (r.last_frame + slots_ > frame) return false;
        vk_.vkDestroyImageView(device_.device, r.view, device_.allocation_callbacks);
        return true;
    });
}

void Physical::rebind(std::uint32_t resource, VkBuffer buffer) { copies_.at(resource).at(0).buffer = buffer; }

}  // namespace xilight::graph::detail
