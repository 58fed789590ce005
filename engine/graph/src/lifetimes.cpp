// Compile step 4: when each resource is first and last used, and the Vulkan
// usage flags its uses add up to.
#include "xilight/graph/plan.hpp"

namespace xilight::graph {

std::vector<ResourcePlan> plan_lifetimes(const Graph& graph, const std::vector<std::uint32_t>& order) {
    const auto& decls = graph.resources();
    std::vector<ResourcePlan> plans(decls.size());
    for (std::uint32_t position = 0; position < order.size(); ++position) {
        for (const Use& use : graph.passes()[order[position]].uses) {
            ResourcePlan& plan = plans[use.resource];
            if (!plan.used) plan.first_use = position;
            plan.used = true;
            plan.last_use = position;
            plan.image_usage |= use.info().image_usage;
            plan.buffer_usage |= use.info().buffer_usage;
        }
    }
    const auto end = static_cast<std::uint32_t>(order.size());
    std::vector<std::uint32_t> with_history;  // persistent resources that have one
    for (std::uint32_t r = 0; r < plans.size(); ++r) {
        const ResourceDecl& res = decls[r];
        ResourcePlan& plan = plans[r];
        if (res.lifetime == Lifetime::persistent && res.history != invalid_index) with_history.push_back(r);
        if (!plan.used) continue;
        plan.image_usage |= res.image.extra_usage;
        plan.buffer_usage |= res.buffer.extra_usage;
        // An export is read after the graph, and what outlives it lives through all of it.
        if (res.exported || res.imported()) plan.last_use = end;
        if (res.persistent()) {
            plan.first_use = 0;
            plan.last_use = end;
            // Made with contents defined from the start: the first execution clears it.
            plan.image_usage |= res.is_image ? VK_IMAGE_USAGE_TRANSFER_DST_BIT : 0;
            plan.buffer_usage |= res.is_image ? 0 : VK_BUFFER_USAGE_TRANSFER_DST_BIT;
        }
        if (res.exported) {
            plan.image_usage |= usage_info(res.export_usage).image_usage;
            plan.buffer_usage |= usage_info(res.export_usage).buffer_usage;
        }
    }
    // A persistent resource and its history are the same two physical copies.
    for (std::uint32_t r : with_history) {
        const std::uint32_t h = decls[r].history;
        if (!plans[r].used && !plans[h].used) continue;
        for (ResourcePlan* p : {&plans[r], &plans[h]}) {
            if (!p->used) *p = {.used = true, .first_use = 0, .last_use = end};
        }
        const VkImageUsageFlags image = plans[r].image_usage | plans[h].image_usage | (decls[r].is_image ? VK_IMAGE_USAGE_TRANSFER_DST_BIT : 0);
        const VkBufferUsageFlags buffer = plans[r].buffer_usage | plans[h].buffer_usage | (decls[r].is_image ? 0 : VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        plans[r].image_usage = plans[h].image_usage = image;
        plans[r].buffer_usage = plans[h].buffer_usage = buffer;
    }
    return plans;
}

}  // namespace xilight::graph
