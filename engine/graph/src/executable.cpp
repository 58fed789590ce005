#include "xilight/graph/executable.hpp"

#include <algorithm>
#include <string>

namespace xilight::graph {
namespace {

void check(VkResult result, const char* what) {
    if (result != VK_SUCCESS) throw VulkanError(what, result);
}

std::string result_name(VkResult result) {
    switch (result) {
    case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
    case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST";
    case VK_ERROR_FORMAT_NOT_SUPPORTED: return "VK_ERROR_FORMAT_NOT_SUPPORTED";
    case VK_ERROR_FEATURE_NOT_PRESENT: return "VK_ERROR_FEATURE_NOT_PRESENT";
    case VK_NOT_READY: return "VK_NOT_READY";
    default: return "VkResult " + std::to_string(static_cast<int>(result));
    }
}

VkImageCreateInfo image_info(const ImageDesc& desc, VkImageUsageFlags usage) {
    return {.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
            .imageType = VK_IMAGE_TYPE_2D,
            .format = desc.format,
            .extent = {desc.extent.width, desc.extent.height, 1},
            .mipLevels = desc.mip_levels,
            .arrayLayers = desc.array_layers,
            .samples = desc.samples,
            .tiling = VK_IMAGE_TILING_OPTIMAL,
            .usage = usage,
            .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
            .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED};
}

VkBufferCreateInfo buffer_info(const BufferDesc& desc, VkBufferUsageFlags usage) {
    return {.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
            .size = desc.size,
            .usage = usage,
            .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
}

// Usages that need (and allow) an image view; transfers work on the image itself.
constexpr VkImageUsageFlags view_usages = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                          VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;

// Asks the device what a transient will need, before creating it (Vulkan 1.3).
MemoryOracle device_oracle(VkDevice device) {
    return [device](const ResourceDecl& res, VkImageUsageFlags image_usage, VkBufferUsageFlags buffer_usage) {
        VkMemoryRequirements2 out{.sType = VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2};
        if (res.is_image) {
            const VkImageCreateInfo info = image_info(res.image, image_usage);
            const VkDeviceImageMemoryRequirements query{.sType = VK_STRUCTURE_TYPE_DEVICE_IMAGE_MEMORY_REQUIREMENTS,
                                                        .pCreateInfo = &info};
            vkGetDeviceImageMemoryRequirements(device, &query, &out);
        } else {
            const VkBufferCreateInfo info = buffer_info(res.buffer, buffer_usage);
            const VkDeviceBufferMemoryRequirements query{
                .sType = VK_STRUCTURE_TYPE_DEVICE_BUFFER_MEMORY_REQUIREMENTS, .pCreateInfo = &info};
            vkGetDeviceBufferMemoryRequirements(device, &query, &out);
        }
        return MemoryRequirements{out.memoryRequirements.size, out.memoryRequirements.alignment,
                                  out.memoryRequirements.memoryTypeBits};
    };
}

std::uint32_t pick_memory_type(VkPhysicalDevice physical, std::uint32_t allowed) {
    VkPhysicalDeviceMemoryProperties props;
    vkGetPhysicalDeviceMemoryProperties(physical, &props);
    for (std::uint32_t i = 0; i < props.memoryTypeCount; ++i) {
        if ((allowed & (1u << i)) && (props.memoryTypes[i].propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)) return i;
    }
    for (std::uint32_t i = 0; i < props.memoryTypeCount; ++i)
        if (allowed & (1u << i)) return i;
    throw VulkanError("choosing a memory type for render-graph transients", VK_ERROR_OUT_OF_DEVICE_MEMORY);
}

}  // namespace

VulkanError::VulkanError(const std::string& what_was_done, VkResult result)
    : std::runtime_error(what_was_done + " failed: " + result_name(result)), result_(result) {}

ExecutableGraph::ExecutableGraph(const DeviceContext& device, Graph graph, CompileOptions options)
    : device_(device), graph_(std::move(graph)) {
    options.memory = device_oracle(device.device);
    plan_ = compile(graph_, options);
    signature_ = graph_.signature();
    try {
        create_transients();
        std::uint32_t family_count = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(device.physical_device, &family_count, nullptr);
        std::vector<VkQueueFamilyProperties> families(family_count);
        vkGetPhysicalDeviceQueueFamilyProperties(device.physical_device, &family_count, families.data());
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(device.physical_device, &props);
        timestamp_period_ns_ = props.limits.timestampPeriod;
        if (device.queue_family < family_count && families[device.queue_family].timestampValidBits > 0 &&
            !plan_.passes.empty()) {
            const VkQueryPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
                                             .queryType = VK_QUERY_TYPE_TIMESTAMP,
                                             .queryCount = static_cast<std::uint32_t>(2 * plan_.passes.size())};
            check(vkCreateQueryPool(device.device, &info, nullptr, &timestamps_), "creating the query pool of the pass timings");
        }
    } catch (...) {
        destroy();
        throw;
    }
    if (device.debug_utils) {
        begin_label_ = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
            vkGetInstanceProcAddr(device.instance, "vkCmdBeginDebugUtilsLabelEXT"));
        end_label_ = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
            vkGetInstanceProcAddr(device.instance, "vkCmdEndDebugUtilsLabelEXT"));
    }
}

ExecutableGraph::~ExecutableGraph() { destroy(); }

void ExecutableGraph::create_transients() {
    const auto& decls = graph_.resources();
    images_.assign(decls.size(), VK_NULL_HANDLE);
    views_.assign(decls.size(), VK_NULL_HANDLE);
    buffers_.assign(decls.size(), VK_NULL_HANDLE);
    owned_.assign(decls.size(), false);
    for (std::uint32_t r = 0; r < decls.size(); ++r) {
        if (!decls[r].imported) continue;
        images_[r] = decls[r].external_image;
        views_[r] = decls[r].external_view;
        buffers_[r] = decls[r].external_buffer;
    }
    for (const MemoryBlock& block : plan_.blocks) {
        const VkMemoryAllocateInfo info{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                                        .allocationSize = block.size,
                                        .memoryTypeIndex = pick_memory_type(device_.physical_device,
                                                                            block.memory_type_bits)};
        std::string names;
        for (std::uint32_t r : block.resources) names += (names.empty() ? "'" : ", '") + decls[r].name() + "'";
        const std::string allocating =
            "allocating " + std::to_string(block.size) + " bytes of device memory for the transients " + names;
        VkDeviceMemory memory = VK_NULL_HANDLE;
        check(vkAllocateMemory(device_.device, &info, nullptr, &memory), allocating.c_str());
        memory_.push_back(memory);
        allocated_bytes_ += block.size;
        for (std::uint32_t r : block.resources) {
            const ResourceDecl& res = decls[r];
            const ResourcePlan& plan = plan_.resources[r];
            owned_[r] = true;
            const std::string what = "creating transient '" + res.name() + "'";
            if (!res.is_image) {
                const VkBufferCreateInfo binfo = buffer_info(res.buffer, plan.buffer_usage);
                check(vkCreateBuffer(device_.device, &binfo, nullptr, &buffers_[r]), what.c_str());
                check(vkBindBufferMemory(device_.device, buffers_[r], memory, 0), what.c_str());
                continue;
            }
            const VkImageCreateInfo iinfo = image_info(res.image, plan.image_usage);
            check(vkCreateImage(device_.device, &iinfo, nullptr, &images_[r]), what.c_str());
            check(vkBindImageMemory(device_.device, images_[r], memory, 0), what.c_str());
            // An image only transfers touch cannot have a view (VUID-VkImageViewCreateInfo-image-04441).
            if ((plan.image_usage & view_usages) == 0) continue;
            // Views of depth images see the depth aspect only, which is what sampling wants.
            const VkImageAspectFlags aspect =
                is_depth_format(res.image.format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
            const VkImageViewCreateInfo vinfo{
                .sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                .image = images_[r],
                .viewType = res.image.array_layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D,
                .format = res.image.format,
                .subresourceRange = {aspect, 0, res.image.mip_levels, 0, res.image.array_layers}};
            check(vkCreateImageView(device_.device, &vinfo, nullptr, &views_[r]), what.c_str());
        }
    }
}

void ExecutableGraph::destroy() {
    for (std::size_t r = 0; r < owned_.size(); ++r) {
        if (!owned_[r]) continue;
        if (views_[r]) vkDestroyImageView(device_.device, views_[r], nullptr);
        if (images_[r]) vkDestroyImage(device_.device, images_[r], nullptr);
        if (buffers_[r]) vkDestroyBuffer(device_.device, buffers_[r], nullptr);
    }
    owned_.clear();
    for (VkDeviceMemory memory : memory_) vkFreeMemory(device_.device, memory, nullptr);
    memory_.clear();
    if (timestamps_) vkDestroyQueryPool(device_.device, timestamps_, nullptr);
    timestamps_ = VK_NULL_HANDLE;
}

void ExecutableGraph::rebind(ImageHandle image, VkImage vk_image, VkImageView view) {
    if (!graph_.resources().at(image.index).imported) throw std::invalid_argument("rebind: image is not imported");
    images_[image.index] = vk_image;
    views_[image.index] = view;
}

void ExecutableGraph::rebind(BufferHandle buffer, VkBuffer vk_buffer) {
    if (!graph_.resources().at(buffer.index).imported) throw std::invalid_argument("rebind: buffer is not imported");
    buffers_[buffer.index] = vk_buffer;
}

void ExecutableGraph::issue(VkCommandBuffer cmd, const BarrierBatch& batch) const {
    if (batch.empty()) return;
    std::vector<VkImageMemoryBarrier2> images;
    for (const ImageBarrier& b : batch.images) {
        const ImageDesc& desc = graph_.resources()[b.resource].image;
        images.push_back({.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
                          .srcStageMask = b.src.stages,
                          .srcAccessMask = b.src.access,
                          .dstStageMask = b.dst.stages,
                          .dstAccessMask = b.dst.access,
                          .oldLayout = b.src.layout,
                          .newLayout = b.dst.layout,
                          .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                          .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                          .image = images_[b.resource],
                          .subresourceRange = {aspect_of(desc.format), 0, desc.mip_levels, 0, desc.array_layers}});
    }
    std::vector<VkBufferMemoryBarrier2> buffers;
    for (const BufferBarrier& b : batch.buffers) {
        buffers.push_back({.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2,
                           .srcStageMask = b.src.stages,
                           .srcAccessMask = b.src.access,
                           .dstStageMask = b.dst.stages,
                           .dstAccessMask = b.dst.access,
                           .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                           .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                           .buffer = buffers_[b.resource],
                           .offset = 0,
                           .size = VK_WHOLE_SIZE});
    }
    const VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                                      .bufferMemoryBarrierCount = static_cast<std::uint32_t>(buffers.size()),
                                      .pBufferMemoryBarriers = buffers.data(),
                                      .imageMemoryBarrierCount = static_cast<std::uint32_t>(images.size()),
                                      .pImageMemoryBarriers = images.data()};
    vkCmdPipelineBarrier2(cmd, &dependency);
}

void ExecutableGraph::begin_rendering(VkCommandBuffer cmd, const PassDecl& pass, VkExtent2D& extent) const {
    std::vector<VkRenderingAttachmentInfo> colors;
    VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    bool has_depth = false;
    for (const Use& use : pass.uses) {
        const UsageInfo& info = usage_info(use.usage);
        if (!info.attachment) continue;
        extent = graph_.resources()[use.resource].image.extent;
        const VkRenderingAttachmentInfo attachment{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                                   .imageView = views_[use.resource],
                                                   .imageLayout = info.layout,
                                                   .loadOp = use.ops.load,
                                                   .storeOp = use.ops.store,
                                                   .clearValue = use.ops.clear};
        if (use.usage == Usage::color_attachment) {
            colors.push_back(attachment);
        } else {
            depth = attachment;
            has_depth = true;
        }
    }
    const VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                                    .renderArea = {{0, 0}, extent},
                                    .layerCount = 1,
                                    .colorAttachmentCount = static_cast<std::uint32_t>(colors.size()),
                                    .pColorAttachments = colors.data(),
                                    .pDepthAttachment = has_depth ? &depth : nullptr};
    vkCmdBeginRendering(cmd, &rendering);
}

void ExecutableGraph::record(VkCommandBuffer cmd) {
    if (timestamps_) vkCmdResetQueryPool(cmd, timestamps_, 0, static_cast<std::uint32_t>(2 * plan_.passes.size()));
    for (std::uint32_t i = 0; i < plan_.passes.size(); ++i) {
        const ScheduledPass& scheduled = plan_.passes[i];
        const PassDecl& pass = graph_.passes()[scheduled.pass];
        if (begin_label_) {
            const VkDebugUtilsLabelEXT label{.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT,
                                             .pLabelName = pass.name.c_str()};
            begin_label_(cmd, &label);
        }
        if (timestamps_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, timestamps_, 2 * i);
        issue(cmd, scheduled.before);
        PassContext context;
        context.cmd = cmd;
        context.pass = &pass;
        context.images = &images_;
        context.views = &views_;
        context.buffers = &buffers_;
        if (pass.kind == PassKind::graphics) begin_rendering(cmd, pass, context.render_extent);
        if (pass.record) pass.record(context);
        if (pass.kind == PassKind::graphics) vkCmdEndRendering(cmd);
        if (timestamps_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, timestamps_, 2 * i + 1);
        if (end_label_) end_label_(cmd);
    }
    issue(cmd, plan_.final_barriers);
}

std::vector<PassTiming> ExecutableGraph::timings() const {
    std::vector<PassTiming> result;
    if (!timestamps_) return result;
    std::vector<std::uint64_t> ticks(2 * plan_.passes.size());
    check(vkGetQueryPoolResults(device_.device, timestamps_, 0, static_cast<std::uint32_t>(ticks.size()),
                                ticks.size() * sizeof(std::uint64_t), ticks.data(), sizeof(std::uint64_t),
                                VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
          "reading the pass timings");
    for (std::size_t i = 0; i < plan_.passes.size(); ++i) {
        const double ns = static_cast<double>(ticks[2 * i + 1] - ticks[2 * i]) * timestamp_period_ns_;
        result.push_back({graph_.passes()[plan_.passes[i].pass].name, ns * 1e-6});
    }
    return result;
}

}  // namespace xilight::graph
