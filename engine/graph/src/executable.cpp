#include "xilight/graph/executable.hpp"

#include "descriptors.hpp"
#include "physical.hpp"
#include "subresources.hpp"
#include "timestamps.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace xilight::graph {
namespace {

constexpr VkAccessFlags2 write_access_bits =
    VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT |
    VK_ACCESS_2_MEMORY_WRITE_BIT;

// Asks the device what a resource will need, before creating it (Vulkan 1.3).
MemoryOracle device_oracle(const VulkanFunctions& vk, VkDevice device) {
    return [&vk, device](const ResourceDecl& res, VkImageUsageFlags image_usage, VkBufferUsageFlags buffer_usage) {
        VkMemoryRequirements2 out{.sType = VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2};
        if (res.is_image) {
            const VkImageCreateInfo info = detail::image_create_info(res.image, image_usage);
            const VkDeviceImageMemoryRequirements query{.sType = VK_STRUCTURE_TYPE_DEVICE_IMAGE_MEMORY_REQUIREMENTS,
                                                        .pCreateInfo = &info};
            vk.vkGetDeviceImageMemoryRequirements(device, &query, &out);
        } else {
            const VkBufferCreateInfo info = detail::buffer_create_info(res.buffer, buffer_usage);
            const VkDeviceBufferMemoryRequirements query{
                .sType = VK_STRUCTURE_TYPE_DEVICE_BUFFER_MEMORY_REQUIREMENTS, .pCreateInfo = &info};
            vk.vkGetDeviceBufferMemoryRequirements(device, &query, &out);
        }
        return MemoryRequirements{out.memoryRequirements.size, out.memoryRequirements.alignment,
                                  out.memoryRequirements.memoryTypeBits};
    };
}

FormatOracle device_formats(const VulkanFunctions& vk, VkPhysicalDevice physical) {
    return [&vk, physical](VkFormat format) {
        VkFormatProperties3 three{.sType = VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_3};
        VkFormatProperties2 two{.sType = VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_2, .pNext = &three};
        vk.vkGetPhysicalDeviceFormatProperties2(physical, format, &two);
        return three.optimalTilingFeatures;
    };
}

// A tracked source state may need no barrier at all: a read after reads in the same layout.
bool needs_barrier(const ResourceState& src, const ResourceState& dst, bool is_image) {
    if (is_image && src.layout != dst.layout) return true;
    if (src.access & write_access_bits) return true;
    return (dst.access & write_access_bits) && src.stages != VK_PIPELINE_STAGE_2_NONE;
}

VkImageMemoryBarrier2 image_barrier(VkImage image, const ResourceState& src, const ResourceState& dst,
                                    const VkImageSubresourceRange& range) {
    return {.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
            .srcStageMask = src.stages,
            .srcAccessMask = src.access & write_access_bits,
            .dstStageMask = dst.stages,
            .dstAccessMask = dst.access,
            .oldLayout = src.layout,
            .newLayout = dst.layout,
            .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
            .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
            .image = image,
            .subresourceRange = range};
}

VkBufferMemoryBarrier2 buffer_barrier(VkBuffer buffer, const ResourceState& src, const ResourceState& dst) {
    return {.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2,
            .srcStageMask = src.stages,
            .srcAccessMask = src.access & write_access_bits,
            .dstStageMask = dst.stages,
            .dstAccessMask = dst.access,
            .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
            .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
            .buffer = buffer,
            .offset = 0,
            .size = VK_WHOLE_SIZE};
}

// The state a first clear leaves. ALL_TRANSFER: the validation layers count
// vkCmdFillBuffer as a copy, vkCmdClearColorImage as a clear.
const ResourceState cleared_image{VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL};
const ResourceState cleared_buffer{VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                   VK_IMAGE_LAYOUT_UNDEFINED};

PassTiming timing_of(const Graph& graph, std::uint32_t pass, double milliseconds) {
    return {graph.passes()[pass].name, milliseconds, {pass, graph.id()}};
}

}  // namespace

std::string result_name(VkResult result) {
    switch (result) {
    case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
    case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST";
    case VK_ERROR_FORMAT_NOT_SUPPORTED: return "VK_ERROR_FORMAT_NOT_SUPPORTED";
    case VK_ERROR_FEATURE_NOT_PRESENT: return "VK_ERROR_FEATURE_NOT_PRESENT";
    case VK_ERROR_INITIALIZATION_FAILED: return "VK_ERROR_INITIALIZATION_FAILED";
    case VK_ERROR_MEMORY_MAP_FAILED: return "VK_ERROR_MEMORY_MAP_FAILED";
    case VK_NOT_READY: return "VK_NOT_READY";
    default: return "VkResult " + std::to_string(static_cast<int>(result));
    }
}

VulkanError::VulkanError(const std::string& what_was_done, VkResult result)
    : std::runtime_error(what_was_done + " failed: " + result_name(result)), result_(result) {}

ExecutableGraph::ExecutableGraph(const DeviceContext& device, Graph graph, ExecutableOptions options)
    : device_(device),
      vk_(VulkanFunctions::load(device.get_instance_proc_addr, device.instance, device.device, device.debug_utils)),
      options_(options),
      graph_(std::move(graph)) {
    if (options_.frames_in_flight == 0) throw GraphError({"ExecutableOptions::frames_in_flight must be >= 1"});
    plan_ = compile(graph_, {.alias_memory = options_.alias_memory,
                             .memory = device_oracle(vk_, device_.device),
                             .formats = device_formats(vk_, device_.physical_device)});
    signature_ = graph_.signature();
    disabled_.assign(graph_.passes().size(), false);
    if (!device_.allocator) {
        own_allocator_ = make_device_allocator(vk_, device_.physical_device, device_.device, device_.allocation_callbacks);
    }
    MemoryAllocator& allocator = device_.allocator ? *device_.allocator : *own_allocator_;
    physical_ = std::make_unique<detail::Physical>(vk_, device_, allocator, graph_, plan_, options_.frames_in_flight);
    allocated_bytes_ = physical_->allocated_bytes();
    descriptors_ = std::make_unique<detail::Descriptors>(vk_, device_, graph_, plan_, options_.frames_in_flight);
    if (options_.timestamps) {
        timestamps_ = std::make_unique<detail::Timestamps>(vk_, device_, static_cast<std::uint32_t>(plan_.passes.size()),
                                                           options_.frames_in_flight);
    }
}

bool checked_access_by_default() noexcept { return XILIGHT_GRAPH_CHECKED_ACCESS; }

ExecutableGraph::~ExecutableGraph() = default;

// Persistent copies that hold nothing yet start as zeros, so that a pass
// may read and update them from the first frame on. Returns them.
std::vector<detail::Copy*> ExecutableGraph::clear_new_persistent(VkCommandBuffer cmd) {
    const auto fresh = physical_->unused_persistent_copies();
    std::vector<detail::Copy*> cleared;
    if (fresh.empty()) return cleared;
    std::vector<VkImageMemoryBarrier2> to_transfer;
    for (const auto& [r, copy] : fresh) {
        if (!graph_.resources()[r].is_image) continue;
        to_transfer.push_back(image_barrier(copy->image, {}, cleared_image, resolve(graph_.resources()[r].image, {})));
    }
    const VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                                      .imageMemoryBarrierCount = static_cast<std::uint32_t>(to_transfer.size()),
                                      .pImageMemoryBarriers = to_transfer.data()};
    if (!to_transfer.empty()) vk_.vkCmdPipelineBarrier2(cmd, &dependency);
    for (const auto& [r, copy] : fresh) {
        cleared.push_back(copy);
        const ResourceDecl& res = graph_.resources()[r];
        if (!res.is_image) {
            vk_.vkCmdFillBuffer(cmd, copy->buffer, 0, VK_WHOLE_SIZE, 0);
            copy->state.subresources.assign(1, cleared_buffer);
            continue;
        }
        const VkImageSubresourceRange range = resolve(res.image, {});
        if (is_depth_format(res.image.format)) {
            const VkClearDepthStencilValue zero{0.0f, 0};
            vk_.vkCmdClearDepthStencilImage(cmd, copy->image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &range);
        } else {
            const VkClearColorValue zero{};
            vk_.vkCmdClearColorImage(cmd, copy->image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &range);
        }
        copy->state.subresources.assign(detail::cell_count(res), cleared_image);
    }
    return cleared;
}

void ExecutableGraph::issue(VkCommandBuffer cmd, const BarrierBatch& batch, std::uint32_t slot) {
    if (batch.empty()) return;
    std::vector<VkImageMemoryBarrier2> images;
    for (const ImageBarrier& b : batch.images) {
        const VkImage image = physical_->copy(b.resource, slot, frames_).image;
        if (!b.src_tracked) {
            images.push_back(image_barrier(image, b.src, b.dst, b.range));
            continue;
        }
        // The source is what the previous frame (or another graph) left, per subresource.
        const TrackedState& state = *physical_->tracked(b.resource, slot, frames_);
        const std::uint32_t layers = layer_count(graph_.resources()[b.resource].image);
        auto src_of = [&](std::uint32_t level, std::uint32_t layer) { return state.subresources[level * layers + layer]; };
        bool uniform = true;
        const ResourceState first = src_of(b.range.baseMipLevel, b.range.baseArrayLayer);
        for (std::uint32_t level = b.range.baseMipLevel; level < b.range.baseMipLevel + b.range.levelCount; ++level)
            for (std::uint32_t layer = b.range.baseArrayLayer; layer < b.range.baseArrayLayer + b.range.layerCount; ++layer)
                uniform = uniform && src_of(level, layer) == first;
        if (uniform) {
            if (needs_barrier(first, b.dst, true)) images.push_back(image_barrier(image, first, b.dst, b.range));
            continue;
        }
        for (std::uint32_t level = b.range.baseMipLevel; level < b.range.baseMipLevel + b.range.levelCount; ++level) {
            for (std::uint32_t layer = b.range.baseArrayLayer; layer < b.range.baseArrayLayer + b.range.layerCount; ++layer) {
                const ResourceState src = src_of(level, layer);
                if (!needs_barrier(src, b.dst, true)) continue;
                images.push_back(image_barrier(image, src, b.dst, {b.range.aspectMask, level, 1, layer, 1}));
            }
        }
    }
    std::vector<VkBufferMemoryBarrier2> buffers;
    for (const BufferBarrier& b : batch.buffers) {
        const VkBuffer buffer = physical_->copy(b.resource, slot, frames_).buffer;
        const ResourceState src = b.src_tracked ? physical_->tracked(b.resource, slot, frames_)->subresources[0] : b.src;
        if (b.src_tracked && !needs_barrier(src, b.dst, false)) continue;
        buffers.push_back(buffer_barrier(buffer, src, b.dst));
    }
    if (images.empty() && buffers.empty()) return;
    const VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                                      .bufferMemoryBarrierCount = static_cast<std::uint32_t>(buffers.size()),
                                      .pBufferMemoryBarriers = buffers.data(),
                                      .imageMemoryBarrierCount = static_cast<std::uint32_t>(images.size()),
                                      .pImageMemoryBarriers = images.data()};
    vk_.vkCmdPipelineBarrier2(cmd, &dependency);
}

void ExecutableGraph::begin_rendering(VkCommandBuffer cmd, const PassDecl& pass, std::uint32_t slot,
                                      VkExtent2D& extent) {
    std::vector<VkRenderingAttachmentInfo> colors;
    VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    bool has_depth = false;
    std::uint32_t layers = 1;
    for (const Use& use : pass.uses) {
        const UsageInfo& info = use.info();
        if (!info.attachment || use.usage == Usage::resolve_attachment) continue;
        const ResourceDecl& res = graph_.resources()[use.resource];
        const VkImageSubresourceRange range = resolve(res.image, use.range);
        extent = detail::mip_extent(res.image, range.baseMipLevel);
        layers = range.layerCount;
        VkRenderingAttachmentInfo attachment{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                             .imageView = physical_->view(use.resource, use.range, slot, frames_),
                                             .imageLayout = info.layout,
                                             .loadOp = use.ops.load,
                                             .storeOp = use.ops.store,
                                             .clearValue = use.ops.clear};
        for (const Use& resolve_use : pass.uses) {
            if (resolve_use.usage != Usage::resolve_attachment || resolve_use.resolve_source != use.resource) continue;
            attachment.resolveMode = resolve_use.resolve_mode;
            attachment.resolveImageView = physical_->view(resolve_use.resource, resolve_use.range, slot, frames_);
            attachment.resolveImageLayout = resolve_use.info().layout;
        }
        if (use.usage == Usage::color_attachment) {
            colors.push_back(attachment);
        } else {
            depth = attachment;
            has_depth = true;
        }
    }
    const VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                                    .renderArea = {{0, 0}, extent},
                                    .layerCount = layers,
                                    .colorAttachmentCount = static_cast<std::uint32_t>(colors.size()),
                                    .pColorAttachments = colors.data(),
                                    .pDepthAttachment = has_depth ? &depth : nullptr};
    vk_.vkCmdBeginRendering(cmd, &rendering);
}

void ExecutableGraph::record(VkCommandBuffer cmd) {
    const std::uint32_t slot = next_slot();
    const bool timed = timestamps_ && timestamps_->enabled();
    if (timed) {
        // The frame last recorded in this set has finished (the engine waited
        // for it before reusing the set), so its results are ready.
        if (frames_ >= options_.frames_in_flight) {
            if (auto ms = timestamps_->read(slot, false)) {
                FrameTimings t{frames_ - options_.frames_in_flight, {}};
                for (std::size_t i = 0; i < plan_.passes.size(); ++i) {
                    t.passes.push_back(timing_of(graph_, plan_.passes[i].pass, (*ms)[i]));
                }
                latest_timings_ = std::move(t);
            }
        }
        timestamps_->reset(cmd, slot);
    }
    physical_->collect(frames_);
    // Until the passes have recorded, the only tracked state that changes is
    // the mark of the persistent copies cleared here. The engine throws away
    // a command buffer whose recording failed, so those hold nothing again.
    const std::vector<detail::Copy*> cleared = clear_new_persistent(cmd);
    try {
        for (std::uint32_t i = 0; i < plan_.passes.size(); ++i) {
            const ScheduledPass& scheduled = plan_.passes[i];
            const PassDecl& pass = graph_.passes()[scheduled.pass];
            if (vk_.vkCmdBeginDebugUtilsLabelEXT) {
                const VkDebugUtilsLabelEXT label{.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT,
                                                 .pLabelName = pass.name.c_str()};
                vk_.vkCmdBeginDebugUtilsLabelEXT(cmd, &label);
            }
            if (timed) timestamps_->write(cmd, slot, 2 * i, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
            issue(cmd, scheduled.before, slot);
            PassContext context;
            context.cmd = cmd;
            context.frame = frames_;
            context.slot = slot;
            context.executable_ = this;
            context.pass_ = &pass;
            context.set_ = descriptors_->prepare(scheduled.pass, slot, frames_, *physical_);
            context.checked_ = options_.checked_access;
            if (!disabled_[scheduled.pass]) {
                if (pass.kind == PassKind::graphics) begin_rendering(cmd, pass, slot, context.render_extent);
                if (pass.record) pass.record(context);
                if (pass.kind == PassKind::graphics) vk_.vkCmdEndRendering(cmd);
            }
            if (timed) timestamps_->write(cmd, slot, 2 * i + 1, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT);
            if (vk_.vkCmdEndDebugUtilsLabelEXT) vk_.vkCmdEndDebugUtilsLabelEXT(cmd);
        }
    } catch (...) {
        for (detail::Copy* copy : cleared) copy->state.subresources.clear();
        throw;
    }
    issue(cmd, plan_.final_barriers, slot);
    // What the next frame (or another graph) starts from.
    for (std::uint32_t r = 0; r < plan_.resources.size(); ++r) {
        const auto& end = plan_.resources[r].end_states;
        if (end.empty()) continue;
        TrackedState* state = physical_->tracked(r, slot, frames_);
        if (!state) continue;
        for (std::size_t c = 0; c < end.size(); ++c) {
            if (end[c] != ResourceState{}) state->subresources[c] = end[c];
        }
    }
    ++frames_;
}

void ExecutableGraph::rebind(ImageHandle image, VkImage vk_image, VkImageView view) {
    if (image.graph != graph_.id() || image.index >= graph_.resources().size() ||
        !graph_.resources()[image.index].imported() || !graph_.resources()[image.index].is_image) {
        throw GraphError({"rebind: not an imported image of this graph"});
    }
    physical_->rebind(image.index, vk_image, view, frames_);
    descriptors_->forget(image.index);
}

void ExecutableGraph::rebind(BufferHandle buffer, VkBuffer vk_buffer) {
    if (buffer.graph != graph_.id() || buffer.index >= graph_.resources().size() ||
        !graph_.resources()[buffer.index].imported() || graph_.resources()[buffer.index].is_image) {
        throw GraphError({"rebind: not an imported buffer of this graph"});
    }
    physical_->rebind(buffer.index, vk_buffer);
    descriptors_->forget(buffer.index);
}

void* ExecutableGraph::host_memory(BufferHandle buffer) const {
    if (buffer.graph != graph_.id() || buffer.index >= graph_.resources().size()) {
        throw GraphError({"host_memory: not a buffer of this graph"});
    }
    const std::uint32_t slot = frames_ == 0 ? 0 : static_cast<std::uint32_t>((frames_ - 1) % options_.frames_in_flight);
    return physical_->copy(buffer.index, slot, frames_ == 0 ? 0 : frames_ - 1).mapped;
}

std::vector<PassTiming> ExecutableGraph::timings() const {
    std::vector<PassTiming> result;
    if (!timestamps_ || !timestamps_->enabled() || frames_ == 0) return result;
    const auto slot = static_cast<std::uint32_t>((frames_ - 1) % options_.frames_in_flight);
    const auto ms = timestamps_->read(slot, true);
    for (std::size_t i = 0; i < plan_.passes.size(); ++i) {
        result.push_back(timing_of(graph_, plan_.passes[i].pass, (*ms)[i]));
    }
    return result;
}

VkImage ExecutableGraph::image(ImageHandle handle, std::uint32_t slot) const {
    if (handle.graph != graph_.id() || handle.index >= graph_.resources().size()) {
        throw GraphError({"image: not an image of this graph"});
    }
    return physical_->copy(handle.index, slot % options_.frames_in_flight, frames_).image;
}

VkImageView ExecutableGraph::view(ImageHandle handle, const Subresources& range, std::uint32_t slot) const {
    if (handle.graph != graph_.id() || handle.index >= graph_.resources().size()) {
        throw GraphError({"view: not an image of this graph"});
    }
    return physical_->view(handle.index, range, slot % options_.frames_in_flight, frames_);
}

VkBuffer ExecutableGraph::buffer(BufferHandle handle, std::uint32_t slot) const {
    if (handle.graph != graph_.id() || handle.index >= graph_.resources().size()) {
        throw GraphError({"buffer: not a buffer of this graph"});
    }
    return physical_->copy(handle.index, slot % options_.frames_in_flight, frames_).buffer;
}

void ExecutableGraph::set_enabled(PassHandle pass, bool enabled) {
    if (pass.graph != graph_.id() || pass.index >= graph_.passes().size()) {
        throw GraphError({"set_enabled: not a pass of this graph"});
    }
    if (!graph_.passes()[pass.index].conditional) {
        throw GraphError({"set_enabled: pass '" + graph_.passes()[pass.index].name +
                          "' is not conditional (PassBuilder::set_conditional)"});
    }
    disabled_[pass.index] = !enabled;
}

bool ExecutableGraph::enabled(PassHandle pass) const {
    if (pass.graph != graph_.id() || pass.index >= graph_.passes().size()) {
        throw GraphError({"enabled: not a pass of this graph"});
    }
    return !disabled_[pass.index];
}

VkDescriptorSetLayout ExecutableGraph::set_layout(PassHandle pass) const {
    if (pass.graph != graph_.id() || pass.index >= graph_.passes().size()) {
        throw GraphError({"set_layout: not a pass of this graph"});
    }
    return descriptors_->layout(pass.index);
}

VkDescriptorSetLayout ExecutableGraph::set_layout(const std::string& pass) const {
    for (std::uint32_t p = 0; p < graph_.passes().size(); ++p)
        if (graph_.passes()[p].name == pass) return descriptors_->layout(p);
    throw GraphError({"set_layout: the graph has no pass '" + pass + "'"});
}

// PassContext ---------------------------------------------------------------

void PassContext::check(std::uint32_t graph_id, std::uint32_t resource, std::uint32_t version, bool is_image) const {
    const Graph& graph = executable_->graph();
    const bool known = graph_id == graph.id() && resource < graph.resources().size() &&
                       graph.resources()[resource].is_image == is_image;
    if (!checked_ && known) return;
    const std::string problem = undeclared_use(graph, *pass_, graph_id, resource, version, is_image);
    if (!problem.empty()) throw GraphError({problem});
    if (!known) throw GraphError({"pass '" + pass_->name + "' records with a handle to no resource"});
}

VkImage PassContext::image(ImageHandle handle) const {
    check(handle.graph, handle.index, handle.version, true);
    return executable_->physical_->copy(handle.index, slot, frame).image;
}

VkImageView PassContext::view(ImageHandle handle) const {
    check(handle.graph, handle.index, handle.version, true);
    // The one part the pass declared, or the whole image.
    const Subresources* part = nullptr;
    for (const Use& use : pass_->uses) {
        if (use.resource != handle.index || !use.is_image) continue;
        if (part && !(*part == use.range)) {
            part = nullptr;
            break;
        }
        part = &use.range;
    }
    return executable_->physical_->view(handle.index, part ? *part : Subresources{}, slot, frame);
}

VkImageView PassContext::view(ImageHandle handle, const Subresources& range) const {
    check(handle.graph, handle.index, handle.version, true);
    return executable_->physical_->view(handle.index, range, slot, frame);
}

VkBuffer PassContext::buffer(BufferHandle handle) const {
    check(handle.graph, handle.index, handle.version, false);
    return executable_->physical_->copy(handle.index, slot, frame).buffer;
}

void* PassContext::host_memory(BufferHandle handle) const {
    check(handle.graph, handle.index, handle.version, false);
    return executable_->physical_->copy(handle.index, slot, frame).mapped;
}

}  // namespace xilight::graph
