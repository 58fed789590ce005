#include "descriptors.hpp"

#include "bindings.hpp"

#include <map>
#include <string>

namespace xilight::graph::detail {
namespace {

void check(VkResult result, const std::string& what) {
    if (result != VK_SUCCESS) throw VulkanError(what, result);
}

void name(const VulkanFunctions& vk, VkDevice device, VkObjectType type, std::uint64_t handle, const std::string& name) {
    if (!vk.vkSetDebugUtilsObjectNameEXT) return;
    const VkDebugUtilsObjectNameInfoEXT info{.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT,
                                             .objectType = type,
                                             .objectHandle = handle,
                                             .pObjectName = name.c_str()};
    vk.vkSetDebugUtilsObjectNameEXT(device, &info);
}

}  // namespace

Descriptors::Descriptors(const VulkanFunctions& vk, const DeviceContext& device, const Graph& graph,
                         const CompiledPlan& plan, std::uint32_t slots)
    : vk_(vk), device_(device), graph_(graph), passes_(graph.passes().size()) {
    std::map<VkDescriptorType, std::uint32_t> counts;
    std::uint32_t sets = 0;
    // Passes that declare the same bindings share one layout (a pass repeated
    // per layer or per iteration), so one pipeline layout serves them all.
    std::map<std::vector<std::uint32_t>, VkDescriptorSetLayout> by_bindings;
    try {
        for (const ScheduledPass& scheduled : plan.passes) {
            const PassDecl& pass = graph.passes()[scheduled.pass];
            const auto bindings = layout_bindings(pass);
            if (bindings.empty()) continue;
            for (const auto& b : bindings) counts[b.descriptorType] += slots;
            sets += slots;
            std::vector<std::uint32_t> key;
            for (const auto& b : bindings) {
                key.insert(key.end(), {b.binding, static_cast<std::uint32_t>(b.descriptorType), b.descriptorCount,
                                       b.stageFlags});
            }
            VkDescriptorSetLayout& shared = by_bindings[key];
            if (!shared) {
                const VkDescriptorSetLayoutCreateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                                           .bindingCount = static_cast<std::uint32_t>(bindings.size()),
                                                           .pBindings = bindings.data()};
                check(vk_.vkCreateDescriptorSetLayout(device.device, &info, device.allocation_callbacks, &shared),
                      "creating the descriptor set layout of pass '" + pass.name + "'");
                layouts_.push_back(shared);
                name(vk_, device.device, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, reinterpret_cast<std::uint64_t>(shared),
                     "pass '" + pass.name + "' set layout");
            }
            passes_[scheduled.pass].layout = shared;
        }
        if (sets == 0) return;
        std::vector<VkDescriptorPoolSize> sizes;
        for (const auto& [type, count] : counts) sizes.push_back({type, count});
        const VkDescriptorPoolCreateInfo pool{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                              .maxSets = sets,
                                              .poolSizeCount = static_cast<std::uint32_t>(sizes.size()),
                                              .pPoolSizes = sizes.data()};
        check(vk_.vkCreateDescriptorPool(device.device, &pool, device.allocation_callbacks, &pool_),
              "creating the render graph's descriptor pool");
        name(vk_, device.device, VK_OBJECT_TYPE_DESCRIPTOR_POOL, reinterpret_cast<std::uint64_t>(pool_),
             "xilight graph descriptor pool");
        for (std::uint32_t p = 0; p < passes_.size(); ++p) {
            PassSets& ps = passes_[p];
            if (!ps.layout) continue;
            const std::vector<VkDescriptorSetLayout> layouts(slots, ps.layout);
            ps.sets.resize(slots);
            const VkDescriptorSetAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                                    .descriptorPool = pool_,
                                                    .descriptorSetCount = slots,
                                                    .pSetLayouts = layouts.data()};
            check(vk_.vkAllocateDescriptorSets(device.device, &alloc, ps.sets.data()),
                  "allocating the descriptor sets of pass '" + graph.passes()[p].name + "'");
            ps.written.assign(slots, std::vector<std::uint64_t>(graph.passes()[p].uses.size(), 0));
            for (std::uint32_t s = 0; s < slots; ++s) {
                name(vk_, device.device, VK_OBJECT_TYPE_DESCRIPTOR_SET, reinterpret_cast<std::uint64_t>(ps.sets[s]),
                     "pass '" + graph.passes()[p].name + "' [frame " + std::to_string(s) + "]");
            }
        }
    } catch (...) {
        destroy();
        throw;
    }
}

Descriptors::~Descriptors() { destroy(); }

void Descriptors::destroy() {
    if (pool_) vk_.vkDestroyDescriptorPool(device_.device, pool_, device_.allocation_callbacks);  // frees the sets
    pool_ = VK_NULL_HANDLE;
    for (VkDescriptorSetLayout layout : layouts_) {
        vk_.vkDestroyDescriptorSetLayout(device_.device, layout, device_.allocation_callbacks);
    }
    layouts_.clear();
    for (PassSets& ps : passes_) ps = {};
}

void Descriptors::forget(std::uint32_t resource) {
    for (std::uint32_t p = 0; p < passes_.size(); ++p) {
        const std::vector<Use>& uses = graph_.passes()[p].uses;
        for (std::vector<std::uint64_t>& slot : passes_[p].written) {
            for (std::size_t u = 0; u < uses.size(); ++u)
                if (uses[u].resource == resource) slot[u] = 0;
        }
    }
}

VkDescriptorSet Descriptors::prepare(std::uint32_t pass, std::uint32_t slot, std::uint64_t frame, Physical& physical) {
    PassSets& ps = passes_[pass];
    if (!ps.layout) return VK_NULL_HANDLE;
    const PassDecl& decl = graph_.passes()[pass];
    std::vector<VkWriteDescriptorSet> writes;
    std::vector<VkDescriptorImageInfo> images;
    std::vector<VkDescriptorBufferInfo> buffers;
    images.reserve(decl.uses.size());
    buffers.reserve(decl.uses.size());
    for (std::size_t u = 0; u < decl.uses.size(); ++u) {
        const Use& use = decl.uses[u];
        if (use.binding == invalid_index) continue;
        const VkDescriptorType type = descriptor_type(use.info(), use.is_image, use.sampler != VK_NULL_HANDLE);
        VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, .dstSet = ps.sets[slot],
                                   .dstBinding = use.binding, .descriptorCount = 1, .descriptorType = type};
        std::uint64_t handle = 0;
        if (use.is_image) {
            const VkImageView view = physical.view(use.resource, use.range, slot, frame);
            handle = reinterpret_cast<std::uint64_t>(view);
            images.push_back({use.sampler, view, use.info().layout});
            write.pImageInfo = &images.back();
        } else {
            const VkBuffer buffer = physical.copy(use.resource, slot, frame).buffer;
            handle = reinterpret_cast<std::uint64_t>(buffer);
            buffers.push_back({buffer, 0, VK_WHOLE_SIZE});
            write.pBufferInfo = &buffers.back();
        }
        if (ps.written[slot][u] == handle) continue;
        ps.written[slot][u] = handle;
        writes.push_back(write);
    }
    if (!writes.empty()) {
        vk_.vkUpdateDescriptorSets(device_.device, static_cast<std::uint32_t>(writes.size()), writes.data(), 0, nullptr);
    }
    return ps.sets[slot];
}

}  // namespace xilight::graph::detail
